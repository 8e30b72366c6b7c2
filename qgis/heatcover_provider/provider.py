"""The heatcover provider: one algorithm per heatcover subcommand."""
from qgis.core import QgsProcessingProvider

from . import algorithms
from .runner import find_binary


class HeatcoverProvider(QgsProcessingProvider):
    def id(self):
        return "heatcover"

    def name(self):
        return "heatcover"

    def longName(self):  # noqa: N802
        return "heatcover (UAV coverage planning)"

    def loadAlgorithms(self):  # noqa: N802
        for cls in algorithms.ALGORITHMS:
            self.addAlgorithm(cls())

    def canBeActivated(self):  # noqa: N802
        return True

    def versionInfo(self):  # noqa: N802
        return "0.1.0"

    def supportsNonFileBasedOutput(self):  # noqa: N802
        return False

    def binary(self):
        return find_binary()
