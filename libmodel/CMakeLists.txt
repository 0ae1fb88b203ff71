# rose::model: the networks in LibTorch (RAFT-Stereo, and RoSe built on it). Every file here
# includes <torch/torch.h>, precompiled by rose_torchscript.
rose_add_torch_library(model
  SOURCES
    src/anti_adverse_enhancement.cpp
    src/channel_attention.cpp
    src/checkpoint.cpp
    src/checkpoint_export.cpp
    src/legacy_checkpoint.cpp
    src/config_reader.cpp
    src/context_encoder.cpp
    src/conv_gru.cpp
    src/correlation.cpp
    src/dpt_features.cpp
    src/feature_encoder.cpp
    src/foundation_model.cpp
    src/foundation_model_config.cpp
    src/fourier_amplitude_filter.cpp
    src/fused_context_encoder.cpp
    src/matching_encoder.cpp
    src/module_provenance.cpp
    src/motion_encoder.cpp
    src/norm_layer.cpp
    src/raft_stereo.cpp
    src/raft_stereo_config.cpp
    src/recurrent_refinement.cpp
    src/residual_block.cpp
    src/rose_config.cpp
    src/rose_network.cpp
    src/selective_kernel_conv.cpp
    src/state_dict.cpp
    src/torch_archive.cpp
    src/training_record.cpp
    src/update_block.cpp
    src/vision_transformer.cpp
    src/vit_block.cpp
    src/weights_file.cpp
  INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/include
  DEPS rose::data nlohmann_json::nlohmann_json)
target_include_directories(rose_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
add_library(rose::model ALIAS rose_model)
