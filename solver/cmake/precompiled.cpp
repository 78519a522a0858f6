// The translation unit that builds the shared precompiled header (precompiled.hpp).
