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
  /**
   * history.csv: a header, then one row per converged step, flushed at once.
   * A failed write throws OutputError and leaves the file ending with the
   * last whole row.
   */
  class HistoryWriter
  {
  public:
    explicit HistoryWriter(const std::string &filename);
    void write(const StepRecord &r);

  private:
    void append(const std::string &line);

    const std::string filename;
    std::ofstream     out;
    /// Bytes of the file that hold whole rows.
    std::size_t       complete = 0;
  };

  /// The console line of a converged step (rotation stages show theta_sh),
  /// with how far the peel has come (contact length, Pi_a / Pi_a0).
  void print_step(const StepRecord &r, const bool rotating, const double Pi_a0);
  /// The start-up banner: the version line (with `machine`, else just the
  /// name), then "what: text" lines.
  void print_banner(const std::vector<std::pair<std::string, std::string>> &lines,
                    const bool                                              machine);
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
   * ParaView output (doc/paraview.md): solution-NNNNN.vtu, the bulk in the
   * deformed configuration with its displacement and Cauchy stress, and
   * pad-NNNNN.vtu, the pad's contact points with gap, tractions and
   * stick/slip state, listed in solution.pvd and pad.pvd with the load
   * parameter as their time. Every file is written whole or not at all
   * (OutputError).
   */
  class VtuWriter
  {
  public:
    explicit VtuWriter(const std::string &directory);

    void write(const unsigned int            step,
               const double                  time,
               const Discretisation<2>      &discretisation,
               const NeoHookean<2>          &material,
               const dealii::Vector<double> &u,
               const PadField               &pad);

    /// The steps and times listed in the .pvd files, which a resumed run
    /// carries over.
    std::vector<std::pair<unsigned int, double>> &listed()
    {
      return records;
    }

    static std::string file_name(const std::string &part, const unsigned int step);

  private:
    const std::string                            directory;
    std::vector<std::pair<unsigned int, double>> records;
  };
} // namespace spatula

#endif
