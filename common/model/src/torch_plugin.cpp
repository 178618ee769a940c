// liblagat_torch.so: the libtorch inference backend as a plugin, so that `solve`
// loads libtorch (and its ~150 MB of resident pages) only when --backend torch asks
// for it. open_policy.cpp dlopens it and takes the loader from this one entry.
#include "lagat/model/torch_backend.hpp"

extern "C" __attribute__((visibility("default"))) void* lagat_torch_policy_loader_v1() {
  return new lagat::PolicyLoader(lagat::torch_policy_loader());
}
