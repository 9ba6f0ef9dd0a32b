# unit tests for src/geometry
