# rose::core: what every library of the toolkit stands on and that knows nothing of stereo:
# errors that name their file, atomic writes, hashing, progress lines, seeded noise, the
# by-name registry, process utilities, the settings reader with its text forms, and the shares
# (--shard i/N) batch jobs split into.
rose_add_library(core
  SOURCES
    src/atomic_file.cpp
    src/error.cpp
    src/freed_memory.cpp
    src/hashing.cpp
    src/median.cpp
    src/procedural_noise.cpp
    src/process_liveness.cpp
    src/progress.cpp
    src/setting_text.cpp
    src/settings_reader.cpp
    src/shard.cpp
  PUBLIC_DEPS
    nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE_DEPS
    PkgConfig::XXHASH OpenSSL::Crypto
)
