# unit tests for src/math
