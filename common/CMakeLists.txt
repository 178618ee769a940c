# One library per concern; only the model library (added later) includes torch.
add_subdirectory(util)
add_subdirectory(mapf)
