# rose::core: what every library of the toolkit stands on and that knows nothing of stereo:
# errors that name their file, atomic writes and the rule for every file a tool writes, JSON read
# within a nesting depth, hashing, progress lines, seeded noise, the
# by-name registry, process utilities, the settings reader with its text forms, and the shares
# (--shard i/N) batch jobs split into.
rose_add_library(core
  SOURCES
    src/atomic_file.cpp
    src/error.cpp
    src/freed_memory.cpp
    src/hashing.cpp
    src/json_text.cpp
    src/median.cpp
    src/output_file.cpp
    src/procedural_noise.cpp
    src/process_exit.cpp
    src/process_liveness.cpp
    src/progress.cpp
    src/regular_file.cpp
    src/setting_text.cpp
    src/settings_reader.cpp
    src/shard.cpp
  PUBLIC_DEPS
    nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE_DEPS
    PkgConfig::XXHASH OpenSSL::Crypto
)
