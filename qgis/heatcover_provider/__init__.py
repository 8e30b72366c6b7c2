"""heatcover Processing provider (QGIS plugin entry point)."""


def classFactory(iface):  # noqa: N802 (QGIS's name)
    from .plugin import HeatcoverPlugin
    return HeatcoverPlugin(iface)
