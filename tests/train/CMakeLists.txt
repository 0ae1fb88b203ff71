# One binary for the training library's tests (see rose_add_torch_test).
rose_add_torch_test(train
  SOURCES
    augmentation_test.cc
    compute_device_test.cc
    epoch_sampler_test.cc
    gradient_averager_test.cc
    loss_known_answers_test.cc
    loss_scale_test.cc
    losses_test.cc
    optimizer_state_test.cc
    recipe_fidelity_test.cc
    resume_plan_test.cc
    starting_weights_test.cc
    training_objective_test.cc
    training_recipe_test.cc
    training_set_test.cc
    trainer_test.cc
    training_state_test.cc
    training_status_test.cc
    validation_test.cc
  DEPS rose::train rose::translate rose::predictors rose_torch_test_support)
