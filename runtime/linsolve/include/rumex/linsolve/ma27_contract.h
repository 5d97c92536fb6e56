/* MA27's four entry points (Harwell's sparse symmetric indefinite solver, as
 * Ipopt calls it), implemented on SuiteSparse: AMD orders, LDL factorizes.
 *
 * Why the MA27 contract: Debian's Ipopt 3.11 can call any MA27 registered at
 * run time (HSLLoader's LSL_setMA27), so speaking this contract puts a fast,
 * allocation-free, reentrant LDL^T under Ipopt without rebuilding Ipopt.
 *
 * What the contract gives and what we do with it:
 *  - rumex_ma27ad (analysis): pattern in 1-based triplets (either triangle,
 *    duplicates allowed, summed). Writes the fill-reducing order and the
 *    symbolic factor (elimination tree, column counts) into IKEEP[3N], and the
 *    workspace the factorization needs into INFO[4] (reals) and INFO[5]
 *    (integers). IW is scratch here.
 *  - rumex_ma27bd (factorization): values in A[0..NZ); the factor goes into
 *    A after them and into IW, so the values survive and the call can be
 *    repeated. IW also keeps the permuted pattern, with copies of IRN, ICN
 *    and the order it was built for: a refactorization of the same structure
 *    in the same IW reuses it, any other structure rebuilds it. INFO[14] is
 *    the exact number of negative eigenvalues (Sylvester: the signs of D). A zero or tiny pivot is reported as rank deficiency,
 *    INFO[0] = 3, which Ipopt answers by regularizing; LA or LIW too short
 *    give INFO[0] = -4 or -3 with the length needed in INFO[1].
 *  - rumex_ma27cd (solve): RHS[N] is overwritten by the solution; W needs
 *    MAXFRT (= 3N) reals of scratch for the solve and the steps of
 *    iterative refinement against the kept matrix (up to ten steps, each
 *    must halve the residual); IW1 is unused.
 * No pivoting happens inside: the order is fixed at analysis (AMD). What
 * pivoting buys, stability, comes instead from three things: a pivot tiny
 * against its row is reported (Ipopt then regularizes), the solve refines
 * iteratively against the kept matrix, and Ipopt's own refinement and
 * inertia correction sit on top (see README, "The linear solver").
 *
 * All state lives in the caller's arrays and nothing is static, so two
 * factorizations may run on two threads at once. No call allocates except
 * the analysis (AMD's and the pattern's temporaries).
 *
 * ICNTL and CNTL are accepted for the contract's sake; only CNTL[2] is read:
 * a pivot with |d| <= CNTL[2] * (largest entry of its row) counts as zero
 * (default 1e-14). */
#ifndef RUMEX_LINSOLVE_MA27_CONTRACT_H
#define RUMEX_LINSOLVE_MA27_CONTRACT_H

#ifdef __cplusplus
extern "C" {
#endif

enum {
  RUMEX_MA27_ICNTL_LENGTH = 30,
  RUMEX_MA27_CNTL_LENGTH = 5,
  RUMEX_MA27_INFO_LENGTH = 20,
  RUMEX_MA27_IKEEP_PER_ROW = 3 /* IKEEP has 3*N entries */
};

/* Indices into INFO. */
enum {
  RUMEX_MA27_INFO_FLAG = 0,          /* 0 ok; 3 singular; <0 error */
  RUMEX_MA27_INFO_ERROR = 1,         /* rank, bad-index count or length needed */
  RUMEX_MA27_INFO_REALS_NEEDED = 4,  /* LA the factorization needs */
  RUMEX_MA27_INFO_INTS_NEEDED = 5,   /* LIW the factorization needs */
  RUMEX_MA27_INFO_FACTOR_NONZEROS = 8,
  RUMEX_MA27_INFO_NEGATIVE_EIGENVALUES = 14
};

/* Values of INFO[0]. */
enum {
  RUMEX_MA27_OK = 0,
  RUMEX_MA27_INDEX_OUT_OF_RANGE = 1, /* warning: such entries are ignored */
  RUMEX_MA27_SINGULAR = 3,
  RUMEX_MA27_BAD_N = -1,
  RUMEX_MA27_BAD_NZ = -2,
  RUMEX_MA27_LIW_TOO_SMALL = -3,
  RUMEX_MA27_LA_TOO_SMALL = -4,
  RUMEX_MA27_NOT_ANALYSED = -7      /* IKEEP does not hold an analysis of this N */
};

void rumex_ma27id(int* ICNTL, double* CNTL);

void rumex_ma27ad(int* N, int* NZ, const int* IRN, const int* ICN, int* IW, int* LIW, int* IKEEP, int* IW1,
                  int* NSTEPS, int* IFLAG, int* ICNTL, double* CNTL, int* INFO, double* OPS);

void rumex_ma27bd(int* N, int* NZ, const int* IRN, const int* ICN, double* A, int* LA, int* IW, int* LIW,
                  int* IKEEP, int* NSTEPS, int* MAXFRT, int* IW1, int* ICNTL, double* CNTL, int* INFO);

/* The last argument is INFO in HSL's MA27 and CNTL in Ipopt 3.11's loader
 * typedef; it is not used, so either may be passed. */
void rumex_ma27cd(int* N, double* A, int* LA, int* IW, int* LIW, double* W, int* MAXFRT, double* RHS, int* IW1,
                  int* NSTEPS, int* ICNTL, void* unused);

#ifdef __cplusplus
}
#endif

#endif
