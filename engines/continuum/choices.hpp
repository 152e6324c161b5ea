// The run-time choices of granular-continuum (problem, model, EOS, Riemann solver, slope limiter, walls,
// 2D seed mode) as enums, each with the one table of its flag names (--problem, --model, --eos, --riemann,
// --limiter, --walls, --perturb-mode): the flags
// are read into these once, and the solver dispatches on them to templates instantiated per choice
// (simulation.cpp).
#pragma once
#include <array>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace granular::euler {

enum class ProblemKind { piston, riemann };
enum class ModelKind { euler, navier_stokes };  // navier_stokes: + viscosity and heat conduction (SPEC section 10)
enum class EosKind { granular, ideal };
enum class RiemannKind { hybrid, hllc, hlle };
enum class LimiterKind { none, central, minmod, vanleer, mc, superbee };
enum class WallKind { reflective, periodic };
enum class PerturbModeKind { entropy, density };  // SPEC section 9

template <class Kind, std::size_t N>
using NameTable = std::array<std::pair<const char*, Kind>, N>;

inline constexpr NameTable<ProblemKind, 2> kProblemNames{
    {{"piston", ProblemKind::piston}, {"riemann", ProblemKind::riemann}}};
inline constexpr NameTable<ModelKind, 2> kModelNames{
    {{"euler", ModelKind::euler}, {"navier-stokes", ModelKind::navier_stokes}}};
inline constexpr NameTable<EosKind, 2> kEosNames{{{"granular", EosKind::granular}, {"ideal", EosKind::ideal}}};
inline constexpr NameTable<RiemannKind, 3> kRiemannNames{
    {{"hybrid", RiemannKind::hybrid}, {"hllc", RiemannKind::hllc}, {"hlle", RiemannKind::hlle}}};
inline constexpr NameTable<LimiterKind, 6> kLimiterNames{{{"none", LimiterKind::none},
                                                          {"central", LimiterKind::central},
                                                          {"minmod", LimiterKind::minmod},
                                                          {"vanleer", LimiterKind::vanleer},
                                                          {"mc", LimiterKind::mc},
                                                          {"superbee", LimiterKind::superbee}}};
inline constexpr NameTable<WallKind, 2> kWallNames{
    {{"reflective", WallKind::reflective}, {"periodic", WallKind::periodic}}};
inline constexpr NameTable<PerturbModeKind, 2> kPerturbModeNames{
    {{"entropy", PerturbModeKind::entropy}, {"density", PerturbModeKind::density}}};

// The flag's accepted words, and the choice a word names (an unknown one throws: the flag parser
// accepts only the table's words).
template <class Kind, std::size_t N>
std::vector<std::string> names(const NameTable<Kind, N>& table) {
  std::vector<std::string> out;
  for (const auto& [name, kind] : table) out.emplace_back(name);
  return out;
}
template <class Kind, std::size_t N>
Kind from_name(const NameTable<Kind, N>& table, const std::string& word) {
  for (const auto& [name, kind] : table)
    if (word == name) return kind;
  throw std::invalid_argument("unknown choice '" + word + "'");
}

}  // namespace granular::euler
