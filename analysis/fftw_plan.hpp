#pragma once
// An FFTW real-to-complex plan of n points and its buffers, freed on every path out (the
// spectra of analysis/spectrum.cpp and the gauge transforms of analysis/reflection.cpp).
#include <fftw3.h>

#include <new>
#include <stdexcept>
#include <string>

namespace surfsph::analysis {

struct FftwPlan {
  double* in = nullptr;
  fftw_complex* out = nullptr;  // n / 2 + 1 bins
  fftw_plan plan = nullptr;
  explicit FftwPlan(int n) {
    in = fftw_alloc_real(std::size_t(n));
    out = fftw_alloc_complex(std::size_t(n / 2 + 1));
    if (!in || !out) {
      fftw_free(out);
      fftw_free(in);
      throw std::bad_alloc();
    }
    plan = fftw_plan_dft_r2c_1d(n, in, out, FFTW_ESTIMATE);  // ESTIMATE: cheap to plan, never touches the input
    if (!plan) {
      fftw_free(out);
      fftw_free(in);
      throw std::runtime_error("FFTW could not plan a transform of " + std::to_string(n) + " points");
    }
  }
  ~FftwPlan() {
    if (plan) fftw_destroy_plan(plan);
    fftw_free(out);
    fftw_free(in);
  }
  FftwPlan(const FftwPlan&) = delete;
  FftwPlan& operator=(const FftwPlan&) = delete;
  void execute() { fftw_execute(plan); }
};

}  // namespace surfsph::analysis
