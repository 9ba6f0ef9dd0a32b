# unit tests for src/context
