#ifndef spatula_output_h
#define spatula_output_h

#include <deal.II/base/point.h>

#include <deal.II/lac/vector.h>

#include <spatula/discretisation.h>
#include <spatula/friction_law.h>
#include <spatula/neo_hookean.h>
#include <spatula/observables.h>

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

  /// summary.json, written to a temporary file and renamed into place.
  void write_summary(const std::string &filename,
                     const RunSummary  &summary,
                     const std::string &parameters_json);

  /// What the pad output shows at each contact point.
  struct PadField
  {
    std::vector<dealii::Point<2>> x; ///< current position
    std::vector<double>           T_n, T_t;
    std::vector<ContactState>     state;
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
