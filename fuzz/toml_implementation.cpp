// toml++ compiled once, instrumented, for the fuzzer (the other files see only its headers).
// Built with -fno-sanitize=unreachable: toml++ 3.3 reaches __builtin_unreachable in
// is_non_ascii_horizontal_whitespace() for some valid multi-line strings, an upstream bug the
// reader cannot avoid (io/toml_precheck.hpp rejects the invalid-TOML cases before parsing).
#define TOML_IMPLEMENTATION
#include <toml++/toml.h>
