add_executable(finetune main.cpp)
target_link_libraries(finetune PRIVATE lagat_util)
