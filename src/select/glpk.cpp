#include "select/glpk.hpp"

#include <dlfcn.h>

#include <mutex>
#include <string>

#include "alphadecomp/errors.hpp"

// The soname found at build time (CMakeLists.txt), then the unversioned name.
#ifndef ALPHADECOMP_GLPK_SONAME
#define ALPHADECOMP_GLPK_SONAME "libglpk.so.40"
#endif

namespace alphadecomp::detail {

namespace {

struct Loaded {
  Glpk api{};
  std::string error;
};

template <typename F>
bool bind(void* lib, const char* name, F& out, std::string& error) {
  out = reinterpret_cast<F>(dlsym(lib, name));
  if (out == nullptr && error.empty()) error = std::string("GLPK has no ") + name;
  return out != nullptr;
}

Loaded load() {
  Loaded l;
  void* lib = nullptr;
  for (const char* name : {ALPHADECOMP_GLPK_SONAME, "libglpk.so"}) {
    lib = dlopen(name, RTLD_NOW | RTLD_LOCAL);
    if (lib) break;
  }
  if (!lib) {
    const char* why = dlerror();
    l.error = std::string("the exact solver needs GLPK (" ALPHADECOMP_GLPK_SONAME "), which could not be loaded") +
              (why ? std::string(": ") + why : std::string());
    return l;
  }
  // Never unloaded: GLPK keeps per-thread state until the process ends.
  Glpk& g = l.api;
  bind(lib, "glp_create_prob", g.create_prob, l.error);
  bind(lib, "glp_delete_prob", g.delete_prob, l.error);
  bind(lib, "glp_free_env", g.free_env, l.error);
  bind(lib, "glp_add_cols", g.add_cols, l.error);
  bind(lib, "glp_add_rows", g.add_rows, l.error);
  bind(lib, "glp_set_col_kind", g.set_col_kind, l.error);
  bind(lib, "glp_set_row_bnds", g.set_row_bnds, l.error);
  bind(lib, "glp_set_mat_row", g.set_mat_row, l.error);
  bind(lib, "glp_set_obj_dir", g.set_obj_dir, l.error);
  bind(lib, "glp_set_obj_coef", g.set_obj_coef, l.error);
  bind(lib, "glp_init_iocp", g.init_iocp, l.error);
  bind(lib, "glp_term_out", g.term_out, l.error);
  bind(lib, "glp_intopt", g.intopt, l.error);
  bind(lib, "glp_mip_status", g.mip_status, l.error);
  bind(lib, "glp_mip_obj_val", g.mip_obj_val, l.error);
  bind(lib, "glp_mip_col_val", g.mip_col_val, l.error);
  return l;
}

}  // namespace

const Glpk& glpk() {
  static std::once_flag once;
  static Loaded loaded;
  std::call_once(once, [] { loaded = load(); });
  if (!loaded.error.empty()) throw GeometryError(loaded.error);
  return loaded.api;
}

}  // namespace alphadecomp::detail
