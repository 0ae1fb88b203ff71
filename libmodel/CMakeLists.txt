# rose::model: the networks in LibTorch (RAFT-Stereo now; the RoSe network builds on it). Every
# file here includes <torch/torch.h>, precompiled once for the library.
rose_add_torch_library(model
  SOURCES
    src/checkpoint.cpp
    src/context_encoder.cpp
    src/conv_gru.cpp
    src/correlation.cpp
    src/feature_encoder.cpp
    src/motion_encoder.cpp
    src/norm_layer.cpp
    src/raft_stereo.cpp
    src/raft_stereo_config.cpp
    src/residual_block.cpp
    src/state_dict.cpp
    src/update_block.cpp
    src/weights_file.cpp
  INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/include
  DEPS rose::data nlohmann_json::nlohmann_json
  PRECOMPILE <torch/torch.h>)
target_include_directories(rose_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
add_library(rose::model ALIAS rose_model)
