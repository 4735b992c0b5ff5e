// RAII owners for SUNDIALS 6.4 objects and flag names. Used by the CVODE and IDA drivers.
#pragma once

#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

#include <cvode/cvode.h>
#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>

namespace heavesim::sundials {

/// Replaces the operations of serial vector `v` (and of every vector later cloned from it: CVODE
/// clones its work vectors from the state vector at CVodeInit) by solver/sundials_vector_ops.cpp's,
/// compiled for this machine: element-wise results bitwise equal to SUNDIALS' own, the fused
/// linear combinations in one pass; N_VWrmsNorm's sum of squares in a fixed order of 16 partial
/// sums (equal to the library's to rounding). Throws std::invalid_argument for a non-serial vector.
void useFastSerialOps(N_Vector v);

class Context {
 public:
  Context() {
    if (SUNContext_Create(nullptr, &ctx_) != 0) throw std::runtime_error("SUNContext_Create failed");
  }
  ~Context() { SUNContext_Free(&ctx_); }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  SUNContext get() const { return ctx_; }

 private:
  SUNContext ctx_ = nullptr;
};

class Vector {
 public:
  Vector(long n, SUNContext ctx) : v_(N_VNew_Serial(n, ctx)) {
    if (!v_) throw std::runtime_error("N_VNew_Serial failed");
  }
  ~Vector() { N_VDestroy(v_); }
  Vector(const Vector&) = delete;
  Vector& operator=(const Vector&) = delete;
  N_Vector get() const { return v_; }
  double* data() const { return N_VGetArrayPointer(v_); }

 private:
  N_Vector v_;
};

struct MatrixDeleter {
  void operator()(_generic_SUNMatrix* A) const { SUNMatDestroy(A); }
};
struct LinearSolverDeleter {
  void operator()(_generic_SUNLinearSolver* S) const { SUNLinSolFree(S); }
};
struct NonlinearSolverDeleter {
  void operator()(_generic_SUNNonlinearSolver* S) const { SUNNonlinSolFree(S); }
};
using Matrix = std::unique_ptr<_generic_SUNMatrix, MatrixDeleter>;
using LinearSolver = std::unique_ptr<_generic_SUNLinearSolver, LinearSolverDeleter>;
using NonlinearSolver = std::unique_ptr<_generic_SUNNonlinearSolver, NonlinearSolverDeleter>;

class CvodeMem {
 public:
  explicit CvodeMem(void* mem) : mem_(mem) {}
  ~CvodeMem() {
    if (mem_) CVodeFree(&mem_);
  }
  CvodeMem(const CvodeMem&) = delete;
  CvodeMem& operator=(const CvodeMem&) = delete;
  void* get() const { return mem_; }

 private:
  void* mem_;
};

class IdaMem {
 public:
  explicit IdaMem(void* mem) : mem_(mem) {}
  ~IdaMem() {
    if (mem_) IDAFree(&mem_);
  }
  IdaMem(const IdaMem&) = delete;
  IdaMem& operator=(const IdaMem&) = delete;
  void* get() const { return mem_; }

 private:
  void* mem_;
};

/// CVODE return flag as its symbolic name (CVodeGetReturnFlagName mallocs the string).
inline std::string cvodeFlagName(int flag) {
  char* s = CVodeGetReturnFlagName(flag);
  std::string r = s ? s : ("flag " + std::to_string(flag));
  std::free(s);
  return r;
}
/// IDA return flag as its symbolic name.
inline std::string idaFlagName(int flag) {
  char* s = IDAGetReturnFlagName(flag);
  std::string r = s ? s : ("flag " + std::to_string(flag));
  std::free(s);
  return r;
}

}  // namespace heavesim::sundials
