// The explorer page's data: per-alpha P~ against the hierarchy,
// tau stops against decompose(), and the page's size and self-containment.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <set>

#include "alphadecomp/alphadecomp.hpp"
#include "alphadecomp/demo.hpp"
#include "alphadecomp/explore.hpp"
#include "explore/page_template.hpp"
#include "test_util.hpp"

namespace alphadecomp {
namespace {

Shape demo(const std::string& name) { return normalize(demo_shape(name).polygon); }

// The page's inline JSON, parsed back.
nlohmann::json page_data(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"data\">";
  const std::size_t a = page.find(open);
  EXPECT_NE(a, std::string::npos);
  const std::size_t b = page.find("</script>", a);
  return nlohmann::json::parse(page.substr(a + open.size(), b - a - open.size()));
}

TEST(Explore, PocketSpanCountsTheVerticesStrictlyInside) {
  const Shape s = demo("comb");
  const PocketHierarchy h = pocket_hierarchy(s, FeatureOptions{});
  int checked = 0;
  for (const auto& sample : h.pockets) {
    for (const PocketNode& p : sample) {
      const PocketSpan span = pocket_span(s, p);
      const auto n = static_cast<int>(s.polygon.boundary(static_cast<std::size_t>(span.boundary)).size());
      for (int j = 0; j < span.count; ++j) {
        const int v = (span.first + j) % n;
        const double forward = std::fmod(v - p.start + n, n);
        EXPECT_GT(forward, 1e-9);
        EXPECT_LT(forward, p.span - 1e-9);
      }
      // The vertices just outside the span are not strictly inside.
      const double before = std::fmod(((span.first - 1 + n) % n) - p.start + n, n);
      EXPECT_TRUE(before <= 1e-9 || before >= p.span - 1e-9);
      ++checked;
    }
  }
  EXPECT_GT(checked, 5);
}

// Over all samples, the vertices P~ of some sample drops are exactly the ones
// the hierarchy flags as in a pocket at some sample.
void expect_union_matches_in_pocket(const Shape& s, const FeatureOptions& fo) {
  const PocketHierarchy h = pocket_hierarchy(s, fo);
  const Polygon& p = s.polygon;
  std::vector<std::vector<char>> dropped(p.boundary_count());
  for (std::size_t k = 0; k < p.boundary_count(); ++k) dropped[k].assign(p.boundary(k).size(), 0);
  for (const auto& sample : h.pockets) {
    for (const PocketNode& node : sample) {
      const PocketSpan span = pocket_span(s, node);
      auto& ring = dropped[static_cast<std::size_t>(span.boundary)];
      for (int j = 0; j < span.count; ++j) ring[(static_cast<std::size_t>(span.first + j)) % ring.size()] = 1;
    }
  }
  EXPECT_EQ(dropped, h.features.in_pocket);
}

TEST(Explore, PerAlphaPocketsCoverInPocket) {
  for (const std::string name : {"comb", "animal", "holes", "star", "bottle"}) {
    SCOPED_TRACE(name);
    expect_union_matches_in_pocket(demo(name), FeatureOptions{});
  }
}

TEST(Explore, SimplifiedAtKeepsMinimaAndDropsPocketVertices) {
  const Shape s = demo("comb");
  const PocketHierarchy h = pocket_hierarchy(s, FeatureOptions{});
  const SimplifiedPolygon first = simplified_at(s, h.pockets.back());
  std::set<int> kept(first.rings[0].begin(), first.rings[0].end());
  ASSERT_FALSE(h.pockets.back().empty());
  for (const PocketNode& node : h.pockets.back()) EXPECT_TRUE(kept.count(node.minimum.index)) << node.minimum.index;
  EXPECT_LT(kept.size(), s.polygon.outer.size());
  // No pockets: P~ is P.
  const SimplifiedPolygon none = simplified_at(s, {});
  EXPECT_EQ(none.rings[0].size(), s.polygon.outer.size());
}

TEST(Explore, TauStopsAreTheConcavitiesPlusTheEnds) {
  FeatureSet fs;
  for (const double c : {0.3, 0.1, 0.1, 0.05, 0.001}) {
    Feature f;
    f.concavity = c;
    fs.features.push_back(f);
  }
  EXPECT_EQ(tau_stops(fs, 0.002, 0.07, 48), (std::vector<double>{0.002, 0.05, 0.07, 0.1, 0.3}));
  // Capped: the largest concavities stay.
  EXPECT_EQ(tau_stops(fs, 0.002, 0.07, 3), (std::vector<double>{0.002, 0.07, 0.3}));
  EXPECT_THROW(tau_stops(fs, -1, 0.05, 10), InputError);
}

TEST(Explore, EachStopIsTheDecompositionAtThatTau) {
  const Shape s = demo("comb");
  ExploreOptions o;
  const ExploreData d = explore_data(s, o);
  ASSERT_GE(d.taus.size(), 3u);
  EXPECT_EQ(d.taus[static_cast<std::size_t>(d.initial_tau)].tau, o.decompose.tau);
  std::set<std::size_t> counts;
  for (const ExploreTau& t : d.taus) {
    Options full;
    full.decompose.tau = t.tau;
    const Result r = decompose(s, full);
    ASSERT_EQ(t.decomposition.components.size(), r.decomposition.components.size()) << "tau " << t.tau;
    for (std::size_t c = 0; c < r.decomposition.components.size(); ++c) {
      EXPECT_EQ(t.decomposition.components[c].outer, r.decomposition.components[c].outer) << "tau " << t.tau;
      EXPECT_EQ(t.decomposition.components[c].holes, r.decomposition.components[c].holes) << "tau " << t.tau;
    }
    EXPECT_EQ(check(s, d.hierarchy.features, t.decomposition, full.decompose), "");
    counts.insert(t.decomposition.components.size());
  }
  // The comb's teeth have different depths, so raising tau merges them one by one.
  EXPECT_GE(counts.size(), 3u);
  EXPECT_EQ(d.taus.back().decomposition.components.size(), 1u);
  EXPECT_EQ(d.taus.back().intolerable, 0);
}

TEST(Explore, UnderPartCutsEachStopIsTheDecompositionAtThatMinStrength) {
  const Shape s = demo("comb");
  ExploreOptions o;
  o.decompose = preset_options(Preset::Natural).decompose;
  const ExploreData d = explore_data(s, o);
  EXPECT_EQ(d.knob, ExploreKnob::MinStrength);
  ASSERT_GE(d.taus.size(), 3u);
  EXPECT_EQ(d.taus[static_cast<std::size_t>(d.initial_tau)].min_strength, o.decompose.parts.min_strength);
  std::set<std::size_t> counts;
  for (std::size_t i = 0; i < d.taus.size(); ++i) {
    const ExploreTau& t = d.taus[i];
    // The stop's decomposition holds from just above the stop before: check it
    // halfway (above the last stop, at twice its value).
    std::vector<double> values{t.min_strength};
    if (i + 1 == d.taus.size()) values.push_back(2 * t.min_strength);
    else if (i > 0) values.push_back(0.5 * (d.taus[i - 1].min_strength + t.min_strength));
    for (const double at : values) {
      Options full = preset_options(Preset::Natural);
      full.decompose.parts.min_strength = at;
      const Result r = decompose(s, full);
      ASSERT_EQ(t.decomposition.components.size(), r.decomposition.components.size()) << "min_strength " << at;
      for (std::size_t c = 0; c < r.decomposition.components.size(); ++c)
        EXPECT_EQ(t.decomposition.components[c].outer, r.decomposition.components[c].outer) << "min_strength " << at;
    }
    DecomposeOptions at = o.decompose;
    at.parts.min_strength = t.min_strength;
    EXPECT_EQ(check(s, d.hierarchy.features, t.decomposition, at), "");
    counts.insert(t.decomposition.components.size());
  }
  EXPECT_GE(counts.size(), 2u);
  EXPECT_EQ(d.taus.back().decomposition.cuts.size(), 0u);
  EXPECT_EQ(d.taus.back().intolerable, 0);
  const nlohmann::json page = page_data(explore_page(s, d, o));
  EXPECT_EQ(page["knob"], "min_strength");
  EXPECT_EQ(page["taus"][0]["min_strength"], d.taus[0].min_strength);
}

TEST(Explore, AlphaViewsHoldEveryBridgeOfTheirSample) {
  const Shape s = demo("animal");
  ExploreOptions o;
  const ExploreData d = explore_data(s, o);
  ASSERT_EQ(d.alphas.size(), d.hierarchy.features.alphas.size());
  for (const ExploreAlpha& a : d.alphas) {
    EXPECT_EQ(a.bridges.size(), bridges(s, a.alpha).size());
    EXPECT_EQ(check_bridges(s, a.alpha, a.bridges), "");
  }
  // More samples than views: evenly picked, both ends kept.
  o.features.alpha_steps = 20;
  o.max_alpha_views = 5;
  const ExploreData few = explore_data(s, o);
  ASSERT_EQ(few.alphas.size(), 5u);
  EXPECT_EQ(few.alphas.front().alpha, few.hierarchy.features.alphas.front());
  EXPECT_EQ(few.alphas.back().alpha, few.hierarchy.features.alphas.back());
}

// The page is kept as src/explore/page.html and compiled in by CMake
// (cmake/embed.cmake): what the library holds is that file, byte for byte,
// so the explorer writes exactly what the page's author sees.
TEST(Explore, EmbeddedPageIsPageHtmlByteForByte) {
  const std::string file = testing::slurp(testing::test_data() / ".." / ".." / "src" / "explore" / "page.html");
  ASSERT_FALSE(file.empty());
  EXPECT_EQ(detail::explore_template(), file);
  EXPECT_NE(file.find("@TITLE@"), std::string::npos);
  EXPECT_NE(file.find("@DATA@"), std::string::npos);
}

TEST(Explore, PageIsSelfContainedAndItsDataDecodes) {
  const Shape s = demo("holes");
  ExploreOptions o;
  o.title = "holes </script> & <b>";
  const std::string page = explore_page(s, o);
  for (const char* external : {"https://", "<link", "src=", "@import", "url("})
    EXPECT_EQ(page.find(external), std::string::npos) << external;
  // The only http:// is the SVG namespace name, never fetched.
  std::size_t at = 0;
  while ((at = page.find("http://", at)) != std::string::npos) {
    EXPECT_EQ(page.compare(at, 26, "http://www.w3.org/2000/svg"), 0);
    ++at;
  }
  EXPECT_NE(page.find("<title>alphadecomp explore: holes &lt;/script&gt; &amp; &lt;b&gt;</title>"), std::string::npos);
  const nlohmann::json j = page_data(page);
  EXPECT_EQ(j["title"], o.title);
  ASSERT_EQ(j["rings"].size(), s.polygon.boundary_count());
  // P's vertices come back exactly from the grid integers, as the page's JS computes them.
  const auto& f = j["frame"];
  for (std::size_t k = 0; k < s.polygon.boundary_count(); ++k) {
    const auto& flat = j["rings"][k];
    for (std::size_t i = 0; i < s.polygon.boundary(k).size(); ++i) {
      const double x = f["origin_x"].get<double>() + flat[2 * i].get<double>() / f["scale"].get<double>();
      const double y = f["origin_y"].get<double>() + flat[2 * i + 1].get<double>() / f["scale"].get<double>();
      EXPECT_EQ(x, s.polygon.boundary(k)[i].x);
      EXPECT_EQ(y, s.polygon.boundary(k)[i].y);
    }
  }
  // Component rings decode to the components' vertices.
  const ExploreData d = explore_data(s, o);
  const auto& stop = j["taus"][static_cast<std::size_t>(d.initial_tau)];
  const Polygon& comp = d.taus[static_cast<std::size_t>(d.initial_tau)].decomposition.components.front();
  Ring decoded;
  const auto& triples = stop["components"][0][0];
  for (std::size_t t = 0; t < triples.size(); t += 3) {
    const auto k = triples[t].get<std::size_t>();
    const Ring& ring = s.polygon.boundary(k);
    for (int m = 0; m < triples[t + 2].get<int>(); ++m)
      decoded.push_back(ring[(triples[t + 1].get<std::size_t>() + static_cast<std::size_t>(m)) % ring.size()]);
  }
  EXPECT_EQ(decoded, comp.outer);
  EXPECT_EQ(j["alphas"].size(), d.alphas.size());
  EXPECT_EQ(j["alphas"][0]["bridges"].size(), 6 * d.alphas[0].bridges.size());
}

// A title such as "<!--<script>" once put the script data into the HTML
// parser's "double escaped" state, so the page drew nothing: every '<', '>',
// '&', U+2028 and U+2029 of the embedded JSON is a \u escape, and the data
// still decodes to the same title.
TEST(Explore, EmbeddedJsonEscapesEveryCharacterTheHtmlParserSees) {
  const Shape s = demo("comb");
  ExploreOptions o;
  o.title = "<!--<script>-1 </script> & \xE2\x80\xA8 \xE2\x80\xA9 \xff";
  const std::string page = explore_page(s, o);
  const std::string open = "<script type=\"application/json\" id=\"data\">";
  const std::size_t a = page.find(open) + open.size();
  const std::size_t b = page.find("</script>", a);
  const std::string data = page.substr(a, b - a);
  for (const char* raw : {"<", ">", "&", "\xE2\x80\xA8", "\xE2\x80\xA9"})
    EXPECT_EQ(data.find(raw), std::string::npos) << raw;
  // A name that is not UTF-8 is written with U+FFFD rather than failing.
  EXPECT_EQ(page_data(page)["title"], "<!--<script>-1 </script> & \xE2\x80\xA8 \xE2\x80\xA9 \xEF\xBF\xBD");
  EXPECT_NE(page.find("<title>alphadecomp explore: &lt;!--&lt;script&gt;-1"), std::string::npos);
}

// A 2000-vertex noisy blob with many pockets: the page stays under 2 MB.
TEST(Explore, PageForTwoThousandVerticesIsUnderTwoMegabytes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-0.04, 0.04);
  Polygon p;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * i / n;
    const double r = 100 * (1 + 0.25 * std::sin(7 * t) + 0.1 * std::sin(23 * t) + noise(rng));
    p.outer.push_back({r * std::cos(t), r * std::sin(t)});
  }
  const Shape s = normalize(p);
  ASSERT_GT(s.polygon.vertex_count(), 1900u);
  ExploreOptions o;
  o.max_taus = 3;  // the size is in the alpha views; each tau stop is a full decompose()
  const std::string page = explore_page(s, o);
  EXPECT_LT(page.size(), 2u * 1024 * 1024);
  const nlohmann::json j = page_data(page);
  EXPECT_GT(j["features"].size(), 20u);
  RecordProperty("page_bytes", static_cast<int>(page.size()));
}

TEST(Explore, RealShapeFromMpeg7) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7");
  const Shape s = normalize(load((data_path_ / "octopus-1.gif").string()).front());
  ExploreOptions o;
  o.max_taus = 4;
  const ExploreData d = explore_data(s, o);
  expect_union_matches_in_pocket(s, FeatureOptions{});
  EXPECT_EQ(d.taus.size(), 4u);
  EXPECT_LT(explore_page(s, d, o).size(), 2u * 1024 * 1024);
}

}  // namespace
}  // namespace alphadecomp
