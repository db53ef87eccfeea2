// The translation unit that builds the shared precompiled headers (src/fragdem/CMakeLists.txt).
