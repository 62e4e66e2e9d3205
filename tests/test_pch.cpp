// The object that carries the test programs' precompiled header (tests/test_pch.h); it defines nothing.
