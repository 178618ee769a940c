# The command-line vocabulary (header-only, CLI11): lagat_cli_checks holds what every
# stage uses (the shared flag names, run_main and its exit codes, the number
# validators), lagat_cli the instance, batch and merge flags and the expert's search
# options that expert and solve share.
add_library(lagat_cli_checks INTERFACE)
target_include_directories(lagat_cli_checks INTERFACE include)
target_link_libraries(lagat_cli_checks INTERFACE CLI11::CLI11)
add_library(lagat_cli INTERFACE)
target_link_libraries(lagat_cli INTERFACE lagat_cli_checks lagat_batch lagat_selector)
