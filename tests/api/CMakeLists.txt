# tests that go through the exported C API of the built libraries
