# The flags expert and solve share (header-only, CLI11): lagat_cli_checks holds the
# number validators every stage uses (train and finetune too), lagat_cli the
# shared instance, batch and merge flags and the expert's search options.
add_library(lagat_cli_checks INTERFACE)
target_include_directories(lagat_cli_checks INTERFACE include)
target_link_libraries(lagat_cli_checks INTERFACE CLI11::CLI11)
add_library(lagat_cli INTERFACE)
target_link_libraries(lagat_cli INTERFACE lagat_cli_checks lagat_batch)
