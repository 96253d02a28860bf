// How human are the parts? Scores decompositions against the human part
// decompositions of the 2D Shape Structure Dataset (Carlier et al., C&G 58,
// 2016) with the definitions of the project's yardstick, gt_eval.py: every
// figure here is the one gt_eval reports under the same name, computed the
// same way (docs/algorithm.md, "Evaluation against human decompositions").
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "alphadecomp/alphadecomp.hpp"

namespace alphadecomp {

// ---------------------------------------------------------------- the stages

struct Triangle {
  int p[3];
};
using TriangleEdge = std::pair<int, int>;  // two triangles that share an edge

// Pairs of triangles that share an edge. Vertices with equal coordinates count
// as one, so repeated outline points do not cut edges; where more than two
// triangles share an edge they are chained in triangle order.
std::vector<TriangleEdge> triangle_adjacency(const std::vector<Point>& points, const std::vector<Triangle>& triangles);

// The connected regions of same-label triangles: a region id per triangle,
// 0.. in the order of each region's first triangle.
std::vector<int> label_regions(const std::vector<std::int64_t>& labels, const std::vector<TriangleEdge>& adjacency);
int region_count(const std::vector<int>& regions);  // largest id + 1

// Agreement of two partitions of the same area elements (ids 0..k-1) whose
// weights sum to 1: with n_ij the weight in part i of a and part j of b,
//   ri  = 1 - sum a_i^2 - sum b_j^2 + 2 sum n_ij^2 (all ordered pairs of points),
//   gce = min(1 - sum n_ij^2 / a_i, 1 - sum n_ij^2 / b_j),
//   lce = 1 - sum n_ij^2 max(1 / a_i, 1 / b_j),
// each clipped to [0, 1]. Throws InputError for partitions of other sizes.
struct PartitionScores {
  double ri = 0;   // area-weighted Rand index, 1 = identical
  double gce = 0;  // global consistency error (Martin et al. 2001), 0 when one refines the other
  double lce = 0;  // local consistency error
};
PartitionScores compare_partitions(const std::vector<int>& a, const std::vector<int>& b,
                                   const std::vector<double>& weight);

// How many parts hold at least `fraction` of the weight.
inline constexpr double kBigPart = 0.01;
int big_parts(const std::vector<int>& parts, const std::vector<double>& weight, double fraction = kBigPart);

// A decomposition laid over the triangles: each triangle goes to the first
// component whose even-odd interior holds its centroid; a centroid no
// component holds goes to the nearest component (boundary distance) and is a
// miss. Components with fewer than 3 vertices are left out (holes likewise).
struct TriangleAssignment {
  std::vector<int> parts;  // component per triangle
  int components = 0;      // components used: the method's part count
  int misses = 0;          // centroids outside every component
  double miss_area = 0;    // their weight
  int overlaps = 0;        // centroids inside two or more components
  double area_ratio = 0;   // the components' area / the triangles' area
  int parts_hit = 0;       // components that received a triangle
};
// Throws InputError when no component has 3 vertices.
TriangleAssignment assign_triangles(const std::vector<Point>& centroids, const std::vector<double>& weight,
                                    double area, const std::vector<Polygon>& components);

// The annotator pairs of the human baseline: every unordered pair when there
// are at most max_pairs of them (or max_pairs <= 0), else max_pairs ordered
// pairs i != j drawn as gt_eval draws them, with numpy's default_rng(seed)
// (PCG64 seeded through SeedSequence), so that sampled shapes score alike.
struct AnnotatorPairs {
  std::vector<std::pair<int, int>> pairs;
  bool sampled = false;
};
AnnotatorPairs annotator_pairs(int annotators, int max_pairs, std::uint64_t seed = 0);

// gt_eval's figures for one method on one shape, averaged over annotators
// (or, for the human baseline, over annotator pairs).
struct ShapeFigures {
  double ri = 0, gce = 0, lce = 0;
  double parts = 0;               // the method's part count
  double human_parts = 0;         // the annotators' mean region count
  double part_diff = 0;           // parts - human_parts
  double abs_part_diff = 0;       // mean over annotators of |parts - parts_annotator|
  double human_parts_median = 0;
  double parts_big = 0;           // parts with >= 1% of the area
  double human_parts_big = 0;
};
// One partition (parts, with n_parts parts) against every annotation (regions).
ShapeFigures score_against(const std::vector<int>& parts, int n_parts, const std::vector<std::vector<int>>& annotations,
                           const std::vector<double>& weight);
// Each annotation against the others over `pairs`: the human-consistency ceiling.
ShapeFigures score_human(const std::vector<std::vector<int>>& annotations, const std::vector<double>& weight,
                         const AnnotatorPairs& pairs);

// "device0-7" -> "device0"; a name without a "-<digits>" tail -> "extra".
std::string shape_class(const std::string& name);

// ---------------------------------------------------------------- a split

// One shape of a split: its triangulation, the area weights and the human
// decompositions as regions.
struct GroundTruth {
  std::string name, cls;
  std::vector<Point> points;
  std::vector<Triangle> triangles;
  std::vector<double> weight;     // triangle area / total area
  std::vector<Point> centroids;
  double area = 0;
  std::vector<TriangleEdge> adjacency;
  std::vector<std::vector<int>> annotations;  // the regions of every usable row
  std::vector<int> majority;                  // the majority vote's regions; empty when missing
};

// A decomposition method to score: its label in the report ("paper",
// "natural", "acd") and its options.
struct EvalMethod {
  std::string label;
  Options options;
};

struct EvalOptions {
  std::vector<EvalMethod> methods{{"paper", Options{}}};
  std::vector<std::string> baselines{"one-part", "human", "majority"};
  std::vector<std::string> classes;  // keep only these classes (empty: all)
  std::vector<std::string> names;    // keep only these shapes (empty: all)
  int human_max_pairs = 20000;
  int jobs = 1;
  // When set, every decomposition is also written to DIR/<label>/<name>.json
  // (decompose's report without timing), which gt_eval reads as candidates.
  std::string parts_dir;
};

// One shape in one method's results.
struct MethodShape {
  std::string name, cls;
  int n_annot = 0, n_tri = 0;
  ShapeFigures figures;
  bool decomposition = false;        // a method's decomposition: the diagnostics below apply
  TriangleAssignment assignment;     // parts per triangle and diagnostics
  std::vector<Polygon> components;   // the decomposition, in the shape's coordinates
  bool human = false;                // the human baseline: pairs_sampled applies
  bool pairs_sampled = false;
};

// Means over shapes of every figure (per_shape keys), the standard error of
// ri, gce and lce, and for decompositions the totals of misses and overlaps.
struct ScoreSummary {
  int n_shapes = 0;
  std::map<std::string, double> means;      // key -> mean, "<metric>_sem" included
  std::map<std::string, long long> totals;  // misses_total, shapes_with_misses, overlaps_total, shapes_with_overlaps
  // The mean of `key`, NaN when absent.
  [[nodiscard]] double operator[](const std::string& key) const;
};

struct MethodReport {
  std::string label;
  bool decomposition = false;  // false: a baseline
  Options options;             // decompositions only
  std::vector<MethodShape> shapes;  // by name
  ScoreSummary summary;
  std::map<std::string, ScoreSummary> per_class;
  // Why shapes are missing from this method: "failed" (name: error),
  // "fewer_than_2_annotations", "no_usable_majority".
  std::map<std::string, std::vector<std::string>> skipped;
};

// Data defects, by kind as gt_eval names them: missing_shape,
// missing_annotation, missing_majority, malformed_* and bad_shape ("name:
// reason"), no_valid_annotation (name), dropped_rows and
// disconnected_triangulation (name -> reason). The file is skipped, or the
// rows are, and the run goes on.
struct DataIssues {
  std::map<std::string, std::vector<std::string>> lists;
  std::map<std::string, std::map<std::string, std::string>> by_shape;
  [[nodiscard]] bool empty() const { return lists.empty() && by_shape.empty(); }
};

struct EvalReport {
  std::string split;
  std::size_t listed = 0;             // shapes listed (after the filters)
  std::vector<MethodReport> methods;  // decompositions in the order given, then the baselines
  std::vector<GroundTruth> shapes;    // every scored shape (annotations dropped), by name
  DataIssues issues;
  double seconds = 0;
  // The method labelled `label`, nullptr when absent.
  [[nodiscard]] const MethodReport* method(const std::string& label) const;
};

// Reads DIR/Shapes, DIR/Annotations and DIR/Majority and scores every method
// and baseline. Throws InputError when DIR/Shapes is missing or a baseline is
// unknown. Output does not depend on options.jobs.
EvalReport evaluate_dataset(const std::string& dir, const EvalOptions& options);

// gt_eval's report layout: {"tool", "split", "n_shapes_listed",
// "data_issues", "methods": {label: {"kind", "source", "params", "summary",
// "per_class", "skipped", "per_shape"}}, "seconds"}; docs/formats.md.
std::string eval_json(const EvalReport& report, bool timing = true);

// The table gt_eval prints: one row per method.
std::string eval_table(const EvalReport& report);

// The gallery: the summary tables, then every scored shape sorted by the RI
// of the method `sort_by` (default: the last alpha-decomposition, else the
// last decomposition), worst first, each with the majority vote and every
// decomposition drawn, and the RI of each. Self-contained (inline SVG, no
// scripts, fonts or network); every text escaped. Throws InputError when no
// method is labelled `sort_by`.
std::string eval_html(const EvalReport& report, const std::string& sort_by = "");

}  // namespace alphadecomp
