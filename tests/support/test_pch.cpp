// The translation unit that builds tests/support/test_pch.hpp's precompiled
// header; the test targets reuse it (tests/CMakeLists.txt).
