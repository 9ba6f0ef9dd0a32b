# unit tests for src/raster
