// Times ACD2D (jmlien/acd2d, Lien & Amato 2006) on one .poly file, for
// bench/peers/acd2d.sh. Built by that script against a checkout of ACD2D
// outside this repository; it uses only ACD2D's public classes.
//
//   acd2d_driver FILE.poly DIAMETER [OUT.poly]
//
// DIAMETER is the minimum enclosing circle's diameter D of the input in its
// own coordinates (the script takes it from `alphadecomp info`). The
// concavity tolerance is 0.05·D, the value alphadecomp uses by default,
// rescaled by ACD2D's own normalisation radius r: tau = 0.05·D / r.
// The measure is hybrid1 with cut direction weights (0, 1), ACD2D's defaults.
// ACD2D keeps static state, so run one process per shape.
//
// Prints one line: decompose_ms=<addPolygon + decomposeAll> components=<n>.
// With OUT.poly, writes the components there (ACD2D's own .poly writer).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>

#include "acd2d.h"
#include "acd2d_concavity.h"

int main(int argc, char** argv)
{
    if (argc < 3 || argc > 4) {
        std::fprintf(stderr, "usage: %s FILE.poly DIAMETER [OUT.poly]\n", argv[0]);
        return 2;
    }
    const double diameter = std::atof(argv[2]);
    std::ifstream in(argv[1]);
    if (!in || !(diameter > 0)) {
        std::fprintf(stderr, "%s: cannot read the input or the diameter\n", argv[1]);
        return 2;
    }
    acd2d::cd_polygon polygon;
    in >> polygon;
    if (polygon.empty()) {
        std::fprintf(stderr, "%s: no chains\n", argv[1]);
        return 2;
    }
    const double r = polygon.front().getRadius();
    polygon.normalize();
    const double tau = 0.05 * diameter / r;

    acd2d::cd_2d acd;
    acd2d::IConcavityMeasure* measure = acd2d::ConcavityMeasureFac::createMeasure("hybrid1");
    acd.updateCutDirParameters(0, 1);
    const auto start = std::chrono::steady_clock::now();
    acd.addPolygon(polygon);
    acd.decomposeAll(tau, measure);
    const auto stop = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(stop - start).count();

    std::size_t components = 0;
    for (const auto& piece : acd.getDoneList()) components += piece.empty() ? 0 : 1;
    if (argc == 4) {
        std::ofstream out(argv[3]);
        out << acd.getDoneList().size() << "\n";
        for (const auto& piece : acd.getDoneList()) out << piece;
        if (!out) {
            std::fprintf(stderr, "%s: cannot write\n", argv[3]);
            return 2;
        }
    }
    std::printf("decompose_ms=%.4f components=%zu\n", ms, components);
    delete measure;
    polygon.destroy();
    acd.destroy();
    return 0;
}
