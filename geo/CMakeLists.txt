# heatcover_geo: rasters, CRSs, the cell grid, tiling, vector I/O (GDAL/OGR/PROJ).
add_library(heatcover_geo STATIC
  Gdal.cpp
  StagedWrite.cpp
  HeatRaster.cpp
  BandLayout.cpp
  Georef.cpp
  GridCrs.cpp
  PixelSampling.cpp
  Raster.cpp
  RasterOptions.cpp
  CellPixels.cpp
  CellStats.cpp
  CellLayer.cpp
  Tiler.cpp
  RasterInfoJson.cpp
  StdinRaster.cpp
  MissionVectors.cpp
  GridPlacement.cpp
  Overview.cpp
)
target_link_libraries(heatcover_geo PUBLIC heatcover_core GDAL::GDAL PROJ::proj)
target_compile_options(heatcover_geo PRIVATE ${HEATCOVER_WARNINGS})
