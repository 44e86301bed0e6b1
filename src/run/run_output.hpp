// run_output.hpp -- what a run writes: params.txt once, the snapshots (text; with vtk=true
// also VTK for ParaView and its collection, vtk_output.hpp; and the state a restart reads),
// conserved.dat.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "run/diagnostics.hpp"
#include "core/io.hpp"
#include "core/parameters.hpp"
#include "core/particles.hpp"
#include "run/restart.hpp"
#include "run/run_options.hpp"
#include "run/vtk_output.hpp"

namespace shatter {

// Stage: what a run writes: params.txt once, the snapshots, conserved.dat (rewritten
// whole with every snapshot and at the end, or at a failure up to the last good step).
// A restarted run continues the snapshot numbers and conserved.dat of the state.
template <int D>
class RunOutput {
public:
    RunOutput(const Scene& scene, const RunOptions& opt, const Parameters& par, const RunState* resumed = nullptr)
        : opt_(opt), par_(par), gravity_(scene.external_gravity ? opt.external_g : 0.0),
          conserved_text_("# shatter conserved quantities of " + opt.problem + "\n" +
                          column_legend(conserved_columns())) {
        prepare_output_directory(opt.out);
        par.write(opt.out + "/params.txt");
        if (resumed) {
            conserved_text_ = resumed->conserved_text;
            number_ = resumed->snapshot_number;
            initial_ = resumed->initial;
            if (opt.vtk) vtk_series_ = earlier_vtk_snapshots(opt.out, number_);
        }
    }
    Conserved record(const Particles<D>& p, double t) {
        const Conserved c = conserved_quantities(p, t, gravity_);
        conserved_text_ += conserved_row(c);
        return c;
    }
    // A new run's first row, which the energy drift refers to (a restart brings its own).
    Conserved record_initial(const Particles<D>& p) { return initial_ = record(p, 0.0); }
    void write_conserved() const { write_file_atomically(opt_.out + "/conserved.dat", conserved_text_); }
    // The snapshot (text, VTK) and the state beside it; `state` brings the run's clock.
    void snapshot(const Particles<D>& p, double t, RunState state) {
        char name[64];
        std::snprintf(name, sizeof name, "/snap_%04d", number_++);
        write_snapshot(opt_.out + name + ".dat", p, t, opt_.problem);
        if (opt_.vtk) {
            write_vtk_snapshot(opt_.out + name + ".vtp", p, t);
            vtk_series_.push_back({number_ - 1, t});
            write_vtk_collection(opt_.out, vtk_series_);
        }
        state.snapshot_number = number_;
        state.initial = initial_;
        state.conserved_text = conserved_text_;
        write_state(opt_.out + name + ".state", p, state, par_, opt_.problem);
        write_conserved();
    }
    int snapshots() const { return number_; }
    double gravity() const { return gravity_; }

private:
    const RunOptions& opt_;
    const Parameters& par_;
    double gravity_;
    std::string conserved_text_;
    int number_ = 0;
    Conserved initial_;
    std::vector<VtkEntry> vtk_series_;  // the snapshots of snapshots.pvd (a restart's earlier ones first)
};

}  // namespace shatter
