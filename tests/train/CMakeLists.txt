rose_add_test(train_losses SOURCES losses_test.cc DEPS rose::train)
target_precompile_headers(train_losses_test REUSE_FROM rose_model)

rose_add_test(train_epoch_sampler SOURCES epoch_sampler_test.cc DEPS rose::train)
target_precompile_headers(train_epoch_sampler_test REUSE_FROM rose_model)

rose_add_test(train_training_recipe SOURCES training_recipe_test.cc DEPS rose::train)
target_precompile_headers(train_training_recipe_test REUSE_FROM rose_model)

rose_add_test(train_training_set SOURCES training_set_test.cc DEPS rose::train rose::translate)
target_precompile_headers(train_training_set_test REUSE_FROM rose_model)
