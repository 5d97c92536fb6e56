/* rumex_nlp.h: the contract between generated NLP modules and every runtime.
 *
 * A generated module describes one parametric nonlinear program
 *
 *     minimize    f(x; p)          over x in R^n
 *     subject to  g_lower <= g(x; p) <= g_upper     (g: R^n -> R^m)
 *                 x_lower <= x <= x_upper
 *
 * through one `rumex_nlp` descriptor, so a runtime can drive any module without
 * knowing its name. This file is model-independent and plain C99; the generator
 * writes it verbatim next to every module. */
#ifndef RUMEX_NLP_H
#define RUMEX_NLP_H

#ifdef __cplusplus
extern "C" {
#endif

/* Bumped whenever a field below changes meaning, moves or is added. */
#define RUMEX_NLP_ABI_VERSION 4

/* Evaluates one output at (x, p).
 *   x    [n]          decision variables, read only
 *   p    [np]         parameters, read only (may be NULL when np == 0)
 *   out  [len]        written; NULL: not written (the values go to scratch in
 *                     w instead: one check per output and call, none per
 *                     element; the work is done either way)
 *   w    [work_size]  caller-owned scratch, contents irrelevant on entry
 * Reentrant: no globals, no allocation; distinct w allow concurrent calls. */
typedef void (*rumex_nlp_eval_fn)(const double* x, const double* p, double* out, double* w);

/* Evaluates the Hessian of the Lagrangian  sigma * f + sum_i lam_g[i] * g_i
 * (lower triangle, nonzeros only) at (x, p).
 *   sigma [1]  objective factor;  lam_g [m]  constraint multipliers.
 * Other arguments as for rumex_nlp_eval_fn. */
typedef void (*rumex_nlp_hess_fn)(const double* x, const double* p, const double* sigma,
                                  const double* lam_g, double* out, double* w);

/* dx/dt = ode(x, u): the continuous model an optimal-control NLP discretises,
 * so that a simulator can integrate exactly the model the controller predicts with.
 *   x [nx], u [nu] read only;  xdot [nx] written (NULL: not written);  w [work_size]. */
typedef void (*rumex_ode_fn)(const double* x, const double* u, double* xdot, double* w);

/* A named stretch of x or p: elements offset .. offset + size - 1, and what
 * they are in order (e.g. "per slot: centre x, centre y, radius, enabled"),
 * or NULL when the model did not say. */
typedef struct rumex_nlp_block {
  const char* name;
  int offset;
  int size;
  const char* description;
} rumex_nlp_block;

/* A named setting the module was generated with, e.g. the horizon. */
typedef struct rumex_nlp_constant {
  const char* name;
  double value;
} rumex_nlp_constant;

/* The row kinds of g_kinds below that every module of models/ocp uses, so
 * that a runtime can tell them apart: rumex's constraint check evaluates the
 * rows of every kind on the applied inputs except dynamics (the plant is not
 * the prediction), obstacle clearance and fence (checked on the driven path
 * against the whole field), so a row of a word of a model's own is checked
 * like a turning-radius row. */
#define RUMEX_ROW_DYNAMICS "dynamics"                 /* x(k+1) = F(x(k), u(k)) */
#define RUMEX_ROW_TURNING_RADIUS "turning radius"     /* no turn tighter than r_min */
#define RUMEX_ROW_INPUT_RATE "input rate"             /* |u(k) - u(k-1)| <= du_max */
#define RUMEX_ROW_OBSTACLE_CLEARANCE "obstacle clearance" /* outside a circle */
#define RUMEX_ROW_FENCE "fence"                       /* inside a half-plane */
#define RUMEX_ROW_TERMINAL_BAND "terminal band"       /* x(N) near the reference */
#define RUMEX_ROW_STOP "stop within a sample"         /* at rest at the end */

/* Optimal-control modules (models/ocp) name these constants beside their
 * sizes: pose_x_state, pose_y_state, pose_heading_state (which states are
 * the pose); speed_input or speed_state (which input or state is the
 * forward speed) and, with speed_state, acceleration_input (the input that
 * drives it); segment_size, obstacle_slot_size and half_plane_slot_size
 * (values per segment and slot). The blocks' descriptions give the order
 * within each block, and p_default holds an unused obstacle or half-plane
 * slot, the same for every slot. */

typedef struct rumex_nlp {
  int abi_version;             /* RUMEX_NLP_ABI_VERSION the module was generated for */
  const char* name;            /* model name, e.g. "hs071" */
  const char* definition_hash; /* 16 hex digits, changes with the model's definition */

  int n;          /* number of decision variables */
  int m;          /* number of constraints */
  int np;         /* number of parameters */
  int nnz_jac_g;  /* nonzeros of the constraint Jacobian */
  int nnz_hess_l; /* nonzeros of the lower triangle of the Lagrangian's Hessian */
  int work_size;  /* doubles of scratch any function below needs in w */

  /* Bounds and defaults; -INFINITY / INFINITY mark a missing bound.
   * Arrays of length 0 are NULL. */
  const double* x_lower;   /* [n] */
  const double* x_upper;   /* [n] */
  const double* g_lower;   /* [m] */
  const double* g_upper;   /* [m] */
  const double* x_init;    /* [n]  default initial point */
  const double* p_default; /* [np] default parameter values */

  rumex_nlp_eval_fn f;      /* out [1]          objective */
  rumex_nlp_eval_fn grad_f; /* out [n]          gradient of f */
  rumex_nlp_eval_fn g;      /* out [m]          constraints */
  rumex_nlp_eval_fn jac_g;  /* out [nnz_jac_g]  Jacobian values, in pattern order */
  rumex_nlp_hess_fn hess_l; /* out [nnz_hess_l] Hessian values, in pattern order */

  /* Sparsity patterns, 0-based, sorted by (row, col); Hessian rows >= cols. */
  const int* jac_g_rows;  /* [nnz_jac_g] constraint index */
  const int* jac_g_cols;  /* [nnz_jac_g] variable index */
  const int* hess_l_rows; /* [nnz_hess_l] */
  const int* hess_l_cols; /* [nnz_hess_l] */

  /* Layout tables, so a runtime can find blocks by name once, at start-up. */
  int n_x_blocks;
  const rumex_nlp_block* x_blocks; /* [n_x_blocks] */
  int n_p_blocks;
  const rumex_nlp_block* p_blocks; /* [n_p_blocks] */
  int n_constants;
  const rumex_nlp_constant* constants; /* [n_constants] */

  /* Optimal-control modules only, else NULL / 0. */
  rumex_ode_fn ode;
  int ode_nx; /* states of the ode */
  int ode_nu; /* inputs of the ode */

  /* What each row of g is, in words ("dynamics", "turning radius", "input
   * rate", "obstacle clearance", "fence", "terminal band", ...), so that a
   * caller can evaluate the rows of one kind (e.g. check the limits an applied
   * input kept) without knowing the model; "" for a row the model left
   * unnamed. NULL when it named none. */
  const char* const* g_kinds; /* [m] */
  /* Optimal-control modules: names and units of the ode's states and inputs
   * (e.g. "v", "m/s"), for logs and figures; NULL when the model gave none. */
  const char* const* state_names; /* [ode_nx] */
  const char* const* state_units; /* [ode_nx] */
  const char* const* input_names; /* [ode_nu] */
  const char* const* input_units; /* [ode_nu] */
} rumex_nlp;

#ifdef __cplusplus
}
#endif

#endif /* RUMEX_NLP_H */
