#pragma once
/// \file reproduce_command.h
/// \brief `episervo reproduce`: every simulation of the paper's Section VI, its figures and a report.
///
/// Runs, with app::runScenario() (plots on), the shipped scenarios of `config/scenarios/`:
///
/// | figure | cases (run directories `DIR/runs/<case>/`) |
/// |---|---|
/// | Fig. 2 | `fig2_a`, `fig2_b`, `fig2_c`; and the same on estimated epipoles (`scenes/default.yaml`): `fig2_a_estimated`, ... |
/// | Fig. 3 | `fig2_c`'s `states.png` and `inputs.png` |
/// | Fig. 4 | `fig4_a`, `fig4_b` |
/// | Fig. 5 / Table I | `table1_f4_d8`, `table1_f6_d8`, `table1_f8_d8`, `table1_f6_d15`, `table1_f6_d20` |
/// | Fig. 6 | `fig6_noise` (estimated epipoles, σ = 1 px, seed 1) |
///
/// and writes the comparison figures `DIR/figures/{fig2,fig2_estimated,fig4,fig5,fig6}_{paths,epipoles}.{png,svg}`,
/// `DIR/figures/fig3_{states,inputs}.{png,svg}` (copies of fig2_c's), and `DIR/report.md`: every figure
/// embedded, Table I beside the paper's values, a table of every case, and one line per claim of the
/// paper saying whether these runs show it (decided from the run summaries).
///
/// Quick mode (`--quick`): `sim.dt_s = 0.02` everywhere and `camera.rate_hz = 10` for the estimated
/// cases (fig6_noise included), so that the whole set runs in well under a minute on 2 cores.

#include <ostream>
#include <string>

#include "episervo/app/exit_status.h"

namespace episervo {
namespace app {

struct ReproduceOptions {
  std::string out_dir = "out/reproduce";  ///< `--out DIR`
  std::string source_dir;                 ///< `--source-dir`: holds config/scenarios/ and scenes/; empty: the
                                          ///< source tree the library was built from (compiled in)
  bool quick = false;                     ///< `--quick`
  unsigned jobs = 0;                      ///< runs in parallel; 0: the number of cores
};

/// Runs every case, then writes the figures and DIR/report.md. One line per run on `out`,
/// errors on `err`. Returns kExitOk when every run and every figure was written (whether the
/// paper's claims hold or not: the report says), kExitBadInput for bad input (no
/// config/scenarios/ in the source directory, a scenario refused, an output directory that
/// cannot be created), kExitFailure otherwise.
int runReproduce(const ReproduceOptions& options, std::ostream& out, std::ostream& err);

}  // namespace app
}  // namespace episervo
