// SPDX-License-Identifier: AGPL-3.0-or-later
// Fluid-only speed: the plugin's pipeline (a fluid-only scene: one "collide-and-stream" stage on the
// Fluid interface) against plain Palabos collideAndStream on the same box and dynamics, in one run.
//
//   build/benchmarks/fluidOnlyBenchmark [--benchmark_repetitions=5]           (1 rank)
//   mpirun -np 2 build/benchmarks/fluidOnlyBenchmark                            (2 ranks)
// Prints million cell updates per second (MLUPS) for each, then the ratio plugin / stock per case.
// Iteration counts are fixed: every rank must run the same number of collective steps (and so random
// interleaving, which draws a different order per rank, is refused on several ranks).
#include <benchmark/benchmark.h>
#include <mpi.h>

#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "SampleReporter.h"
#include "palabos-ibm/core/StagePipeline.h"
#include "palabos-ibm/fluid/PalabosFluid.h"

namespace {

using namespace pibm;
constexpr plb::plint kN = 64;  // box of kN^3 cells, periodic, as in a fluid-only scene
constexpr int kSteps = 30;     // collide-and-stream steps per timed iteration
constexpr double kOmega = 1.0 / 0.6;

template <template <typename U> class Descriptor>
void stockPalabos(benchmark::State& state, plb::Dynamics<double, Descriptor>* dynamics) {
    plb::MultiBlockLattice3D<double, Descriptor> lattice(kN, kN, kN, dynamics);
    lattice.periodicity().toggleAll(true);
    plb::initializeAtEquilibrium(lattice, lattice.getBoundingBox(), 1.0,
                                 plb::Array<double, 3>(0.01, 0.0, 0.0));
    lattice.initialize();
    for (auto _ : state) {
        for (int s = 0; s < kSteps; ++s) lattice.collideAndStream();
    }
    state.counters["MLUPS"] = benchmark::Counter(static_cast<double>(kN * kN * kN) * kSteps * 1e-6,
                                                 benchmark::Counter::kIsIterationInvariantRate);
}

void pluginPipeline(benchmark::State& state, FluidModel model) {
    auto fluid = makeFluid(model, kN, kN, kN);
    fluid->setBoundaries(DomainBoundaries{});
    fluid->initialize(1.0, {0.01, 0.0, 0.0});
    StagePipeline pipeline;
    pipeline.add("collide-and-stream", model.describe(), [&](long) { fluid->collideAndStream(); });
    long step = 0;
    for (auto _ : state) {
        for (int s = 0; s < kSteps; ++s) pipeline.runStep(++step);
    }
    state.counters["MLUPS"] = benchmark::Counter(static_cast<double>(kN * kN * kN) * kSteps * 1e-6,
                                                 benchmark::Counter::kIsIterationInvariantRate);
}

FluidModel model(LatticeKind lattice, Collision collision, bool forced) {
    FluidModel m;
    m.lattice = lattice;
    m.collision = collision;
    m.omega = kOmega;
    m.smagorinsky = 0.14;
    m.forced = forced;
    return m;
}

// The MLUPS of every run; the plugin/stock ratios at the end.
void printRatios(const bench::SampleReporter& r) {
    std::printf("\n%-34s %12s %12s %8s\n", "case (median of repetitions)", "stock MLUPS", "plugin MLUPS",
                "ratio");
    for (const char* name : {"D3Q19_BGK", "D3Q27_BGK", "ForcedD3Q27_Smagorinsky"}) {
        const double stock = r.median("stock/" + std::string(name));
        const double plugin = r.median("plugin/" + std::string(name));
        std::printf("%-34s %12.2f %12.2f %8.3f\n", name, stock, plugin, stock > 0 ? plugin / stock : 0.0);
    }
}

}  // namespace

int main(int argc, char** argv) {
    plb::plbInit(&argc, &argv);
    using plb::descriptors::D3Q19Descriptor;
    using plb::descriptors::D3Q27Descriptor;
    using plb::descriptors::ForcedD3Q27Descriptor;
    // Stock and plugin cases alternate, so that drifts of a shared machine hit both alike.
    auto reg = [](const char* name, auto fn) {
        benchmark::RegisterBenchmark(name, fn)->Iterations(4)->Unit(benchmark::kMillisecond)->UseRealTime();
    };
    reg("stock/D3Q19_BGK", [](benchmark::State& s) {
        stockPalabos<D3Q19Descriptor>(s, new plb::BGKdynamics<double, D3Q19Descriptor>(kOmega));
    });
    reg("plugin/D3Q19_BGK",
        [](benchmark::State& s) { pluginPipeline(s, model(LatticeKind::D3Q19, Collision::BGK, false)); });
    reg("stock/D3Q27_BGK", [](benchmark::State& s) {
        stockPalabos<D3Q27Descriptor>(s, new plb::BGKdynamics<double, D3Q27Descriptor>(kOmega));
    });
    reg("plugin/D3Q27_BGK",
        [](benchmark::State& s) { pluginPipeline(s, model(LatticeKind::D3Q27, Collision::BGK, false)); });
    reg("stock/ForcedD3Q27_Smagorinsky", [](benchmark::State& s) {
        stockPalabos<ForcedD3Q27Descriptor>(
            s, new plb::GuoExternalForceSmagorinskyBGKdynamics<double, ForcedD3Q27Descriptor>(kOmega, 0.14));
    });
    reg("plugin/ForcedD3Q27_Smagorinsky", [](benchmark::State& s) {
        pluginPipeline(s, model(LatticeKind::D3Q27, Collision::Smagorinsky, true));
    });

    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    for (int i = 1; i < argc; ++i) {
        // Random interleaving draws a different order on each rank: their collective steps would not match.
        if (size > 1 && std::string(argv[i]).rfind("--benchmark_enable_random_interleaving=true", 0) == 0) {
            if (rank == 0) std::fprintf(stderr, "error: random interleaving works on one rank only\n");
            return 2;
        }
    }
    benchmark::Initialize(&argc, argv);
    if (rank == 0) {
        bench::SampleReporter reporter([](const benchmark::BenchmarkReporter::Run& run) {
            const auto it = run.counters.find("MLUPS");
            return it != run.counters.end() ? it->second.value : 0.0;
        });
        benchmark::RunSpecifiedBenchmarks(&reporter);
        printRatios(reporter);
    } else {
        bench::SilentReporter reporter;
        benchmark::RunSpecifiedBenchmarks(&reporter);
    }
    return 0;
}
