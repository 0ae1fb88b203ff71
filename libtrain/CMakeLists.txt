# rose::train: RoSe's training steps in LibTorch (losses, data, schedule, checkpoints, the loop).
# Every file includes LibTorch; they reuse rose_torchscript's precompiled headers.
rose_add_torch_library(train
  SOURCES
    src/augmentation.cpp
    src/distributed.cpp
    src/epoch_sampler.cpp
    src/learning_rate.cpp
    src/loss_scale.cpp
    src/losses.cpp
    src/optimizer_state.cpp
    src/recipe_fidelity.cpp
    src/resume_plan.cpp
    src/starting_weights.cpp
    src/trainer.cpp
    src/training_network.cpp
    src/training_objective.cpp
    src/training_recipe.cpp
    src/training_run_request.cpp
    src/training_set.cpp
    src/training_state.cpp
    src/training_status.cpp
    src/validation.cpp
    src/validation_holdout.cpp
  INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/include
  DEPS rose::model rose_eval_torch rose::torchscript rose::catalog nlohmann_json::nlohmann_json)
target_include_directories(rose_train PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rose_train PRIVATE TBB::tbb yaml-cpp opencv_imgproc)
add_library(rose::train ALIAS rose_train)
