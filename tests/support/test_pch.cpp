// The translation unit that compiles tests/support/test_pch.h into the precompiled header
// every test executable reuses (GBR_TEST_PCH). Empty: CMake includes the header itself.
