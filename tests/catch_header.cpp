// Nothing of its own: the target that builds Catch2's precompiled header,
// which every test executable reuses (tests/CMakeLists.txt).
