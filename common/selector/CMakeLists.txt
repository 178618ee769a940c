# lagat_selector: the learned seed prior of the LNS refinement: its counterfactual
# labels (HDF5), its fit (logistic regression, Eigen) and its file. Torch-free.
find_package(nlohmann_json 3 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(lagat_selector src/seed_fit.cpp src/seed_labels.cpp src/seed_prior_file.cpp)
target_include_directories(lagat_selector PUBLIC include)
target_link_libraries(lagat_selector PUBLIC lagat_refine lagat_mapf lagat_util
                      lagat_search
                      nlohmann_json::nlohmann_json PRIVATE lagat_h5 Eigen3::Eigen)
