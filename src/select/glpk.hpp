// Private: GLPK, loaded the first time the exact solver runs. A program that
// never asks for --solver exact then never maps libglpk and the five
// libraries it pulls in (SuiteSparse, zlib, ltdl): a sixth of a small run's
// start-up.
#pragma once
#include <glpk.h>

namespace alphadecomp::detail {

// The GLPK functions the exact solver calls.
struct Glpk {
  decltype(&glp_create_prob) create_prob;
  decltype(&glp_delete_prob) delete_prob;
  decltype(&glp_free_env) free_env;
  decltype(&glp_add_cols) add_cols;
  decltype(&glp_add_rows) add_rows;
  decltype(&glp_set_col_kind) set_col_kind;
  decltype(&glp_set_row_bnds) set_row_bnds;
  decltype(&glp_set_mat_row) set_mat_row;
  decltype(&glp_set_obj_dir) set_obj_dir;
  decltype(&glp_set_obj_coef) set_obj_coef;
  decltype(&glp_init_iocp) init_iocp;
  decltype(&glp_term_out) term_out;
  decltype(&glp_intopt) intopt;
  decltype(&glp_mip_status) mip_status;
  decltype(&glp_mip_obj_val) mip_obj_val;
  decltype(&glp_mip_col_val) mip_col_val;
};

// GLPK, loaded on the first call (thread-safe). Throws GeometryError naming
// the library when it cannot be loaded.
const Glpk& glpk();

}  // namespace alphadecomp::detail
