#ifndef spatula_output_h
#define spatula_output_h

#include <deal.II/base/point.h>

#include <deal.II/lac/vector.h>

#include <spatula/discretisation.h>
#include <spatula/neo_hookean.h>
#include <spatula/observables.h>
#include <spatula/pad_effect.h>

#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace spatula
{
  /// history.csv: a header, then one row per converged step, flushed at once.
  class HistoryWriter
  {
  public:
    explicit HistoryWriter(const std::string &filename);
    void write(const StepRecord &r);

  private:
    std::ofstream out;
  };

  /// The console line of a converged step (rotation stages show theta_sh).
  void print_step(const StepRecord &r, const bool rotating);
  /// The console line of an instability passed.
  void print_jump(const Jump &j);
  /// The console summary at the end of a run: status, events, alpha*,
  /// counters, energy balance and, if asked, the timings.
  void print_summary(const RunSummary &s, const bool timings, const std::string &directory);

  /// summary.json, written to a temporary file and renamed into place.
  void write_summary(const std::string &filename,
                     const RunSummary  &summary,
                     const std::string &parameters_json);

  /// What the pad output shows at each contact point: its current position
  /// and the fields of the scene's effects.
  struct PadField
  {
    std::vector<dealii::Point<2>> x;
    PadFields                     fields;
  };

  /**
   * ParaView output: solution-NNNNN.vtu (displacement, Cauchy stress) and
   * pad-NNNNN.vtu (gap, tractions and stick/slip state at the contact
   * points), both listed per step in solution.pvd.
   */
  class VtuWriter
  {
  public:
    explicit VtuWriter(const std::string &directory);

    void write(const unsigned int           step,
               const double                 ubar,
               const Discretisation<2>     &discretisation,
               const NeoHookean<2>         &material,
               const dealii::Vector<double> &u,
               const PadField              &pad);

    /// The files listed in solution.pvd, which a resumed run carries over.
    std::vector<std::pair<unsigned int, std::string>> &listed()
    {
      return records;
    }

  private:
    const std::string                                directory;
    std::vector<std::pair<unsigned int, std::string>> records;
  };
} // namespace spatula

#endif
