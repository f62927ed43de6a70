// Writes the C++ source of core/numerics/fft_wisdom.hpp's table: for every transform length the
// kernel banks can ask for (core/response/duhamel_convolution.hpp fast_fft_size: 4 * 2^a 3^b 5^c,
// here up to kMaxSize), the FFTW wisdom of its real forward and inverse plans made with
// FFTW_ESTIMATE, each length planned from no wisdom at all. Run at build time on the machine that
// builds the programs (cmake: core/CMakeLists.txt).
//
// Why: FFTW_ESTIMATE measures nothing, but its planner still searches the algorithms, about
// 10 ms of CPU for the two plans of an 11,520-point transform, every process; the transforms
// themselves take 0.05 ms. With the wisdom of that same search imported first, the planner makes
// the same plan (the same arithmetic, bit for bit) in a fraction of that.
//
// Wisdom written here on one processor is safe on any other (the .deb and the container image are
// built on one machine and run on others). What FFTW 3.3.10 does with it (its sources and manual):
// - fftw_import_wisdom_from_string refuses the whole text, returning 0 and leaving the planner's
//   table as it was, unless its first line names the same FFTW version and precision and carries
//   the same signature: an MD5 over sizeof(double) and the name and id of every solver
//   registered in the running process (kernel/planner.c, imprt and signature_of_configuration).
//   The SIMD codelets (SSE2, AVX, AVX2, AVX-512, ...) are registered only when the running
//   processor has that instruction set (dft/conf.c and rdft/conf.c: `if (X(have_simd_avx2)())`),
//   so a processor with other SIMD support, or another FFTW build, has another signature, and
//   the lengths are planned by searching, exactly as without the wisdom;
// - a record is accepted only if every solver it names is registered here (slookup); if a
//   named solver then declines the problem, the planner marks the wisdom bogus and
//   fftw_plan_* forgets all wisdom and plans again without it (planner.c mkplan,
//   api/apiplan.c mkplan), so a plan is never missing because of wisdom;
// - with the same signature, FFTW_ESTIMATE ranks candidate plans by their operation counts
//   alone (planner.c evaluate_plan), not by timing, so the search on the running machine would
//   choose the plan the wisdom names. The manual ("Caveats in Using Wisdom") says the only cost
//   of wisdom from another processor is a plan tuned for that one: never a wrong transform.
// Every plan is an exact algorithm for its length; RealFft's tests check the transforms against
// the definition of the DFT (tests/core/numerics/real_fft_test.cpp).
//
// Build cost (CPU seconds, measured one by one on the 2-core build machine): every length up to
// 2^20 was 386 lengths, 5.3 s to plan and 2.1 s to compile the 800 kB table; 82 % of the
// planning was the lengths above 2^16. Up to kMaxSize = 2^16 (kEmbeddedFftWisdomMaxSize) it is
// 201 lengths, 0.9 s to plan and 1.1 s to compile 347 kB, with the same record for each of them
// (docs/performance.md, "Build time"). The examples' banks use 1,152 to 2,880 points; 2^16 is a record more than 20
// times the longest of them. A longer transform is planned at run time, where the planner's
// search is small beside the job's own work on such a record.
//
//   fft_wisdom_generator OUT.cpp

#include <fftw3.h>

#include "core/numerics/fft_wisdom.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <set>
#include <string>

namespace {

constexpr std::size_t kMaxSize = aeroresp::response::kEmbeddedFftWisdomMaxSize;

std::set<std::size_t> bank_sizes() {
  std::set<std::size_t> sizes;
  for (std::size_t p2 = 4; p2 <= kMaxSize; p2 *= 2) {
    for (std::size_t p23 = p2; p23 <= kMaxSize; p23 *= 3) {
      for (std::size_t n = p23; n <= kMaxSize; n *= 5) sizes.insert(n);
    }
  }
  return sizes;
}

// The wisdom of one length's two plans, from no other wisdom.
std::string wisdom_of(std::size_t size) {
  fftw_forget_wisdom();
  double* sequence = static_cast<double*>(fftw_malloc(sizeof(double) * size));
  fftw_complex* spectrum = static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * (size / 2 + 1)));
  const int n = static_cast<int>(size);
  fftw_plan forward = fftw_plan_dft_r2c_1d(n, sequence, spectrum, FFTW_ESTIMATE);
  fftw_plan inverse = fftw_plan_dft_c2r_1d(n, spectrum, sequence, FFTW_ESTIMATE);
  std::string text;
  if (forward != nullptr && inverse != nullptr) {
    char* exported = fftw_export_wisdom_to_string();
    if (exported != nullptr) text = exported;
    std::free(exported);
  }
  if (forward != nullptr) fftw_destroy_plan(forward);
  if (inverse != nullptr) fftw_destroy_plan(inverse);
  fftw_free(sequence);
  fftw_free(spectrum);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fft_wisdom_generator OUT.cpp\n";
    return 2;
  }
  std::string table;
  std::size_t count = 0;
  for (const std::size_t size : bank_sizes()) {
    const std::string wisdom = wisdom_of(size);
    if (wisdom.empty() || wisdom.find(")fftw\"") != std::string::npos) continue;
    table += "    {" + std::to_string(size) + "u, R\"fftw(" + wisdom + ")fftw\"},\n";
    ++count;
  }
  const std::string tmp = std::string(argv[1]) + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << "// Generated by cmake/fft_wisdom_generator.cpp at build time; do not edit.\n"
           "#include \"core/numerics/fft_wisdom.hpp\"\n\n"
           "#include <algorithm>\n#include <array>\n\n"
           "namespace aeroresp::response {\nnamespace {\n\n"
           "struct FftWisdomEntry {\n  std::size_t size;\n  std::string_view wisdom;\n};\n\n"
           "constexpr std::array<FftWisdomEntry, " << count << "> kFftWisdom{{\n" << table << "}};\n\n"
           "}  // namespace\n\n"
           "std::string_view embedded_fft_wisdom(std::size_t size) {\n"
           "  const auto* it = std::lower_bound(kFftWisdom.begin(), kFftWisdom.end(), size,\n"
           "                                    [](const FftWisdomEntry& e, std::size_t n) { return e.size < n; });\n"
           "  return it != kFftWisdom.end() && it->size == size ? it->wisdom : std::string_view();\n"
           "}\n\n"
           "}  // namespace aeroresp::response\n";
    if (!out) {
      std::cerr << "fft_wisdom_generator: cannot write " << tmp << "\n";
      return 1;
    }
  }
  if (std::rename(tmp.c_str(), argv[1]) != 0) {
    std::cerr << "fft_wisdom_generator: cannot write " << argv[1] << "\n";
    return 1;
  }
  return 0;
}
