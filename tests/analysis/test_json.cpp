// The JSON writer, read back by Python's json module (an independent parser).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/analyzer.hpp"
#include "analysis/json.hpp"
#include "analysis/run_summary.hpp"
#include "fixtures.hpp"

namespace thicken::analysis {
namespace {

TEST(Json, EscapesAndNumbers) {
  std::ostringstream os;
  JsonWriter w(os);
  w.begin_object()
      .field("s", "a\"b\\c\n\x01")
      .field("x", 0.1)
      .field("big", 1e300)
      .field("nan", std::nan(""))
      .field("i", std::int64_t{-42})
      .field("t", true);
  w.key("a").begin_array().value(1).begin_object().end_object().begin_array().end_array().end_array();
  w.end_object();
  EXPECT_EQ(os.str(),
            "{\"s\":\"a\\\"b\\\\c\\n\\u0001\",\"x\":0.1,\"big\":1e+300,\"nan\":null,\"i\":-42,"
            "\"t\":true,\"a\":[1,{},[]]}");
}

// A real document: the lattice and a random configuration, parsed by /usr/bin/python3 and
// checked field by field.
TEST(Json, AnalysisDocumentParsesInPython) {
  if (std::system("/usr/bin/python3 -c 'import json' > /dev/null 2>&1") != 0) GTEST_SKIP() << "no /usr/bin/python3";
  AnalysisOptions o;
  o.k = {2, 4, 7};
  o.kcore = true;
  o.slab_width = 0.99;
  Analyzer an(o);
  std::vector<SampleResult> frames;
  frames.push_back(an.analyze(testing::cubic_lattice(5, 0.99)));
  Snapshot r = testing::random_config(800, 6.0, 1, false, 1.0);
  r.strain = 12.5;
  frames.push_back(an.analyze(r));
  SummaryOptions so;
  so.strain_min = 0.0;
  frames[0].strain = 11.0;
  const RunSummary sum = summarize(frames, so);
  const auto path = std::filesystem::temp_directory_path() / ("thicken_json_" + std::to_string(::getpid()) + ".json");
  {
    std::ofstream f(path);
    const std::vector<std::string> src = {"dump \"1\".lammpstrj"};
    write_analysis_json(f, src, o, frames, sum);
  }
  const std::string check =
      "/usr/bin/python3 -c \"import json,sys; d=json.load(open(sys.argv[1])); "
      "f=d['frames']; k=f[0]['kneighbour']; "
      "assert d['sources']==['dump \\\"1\\\".lammpstrj']; "
      "assert d['options']['k']==[2,4,7] and d['options']['criterion']=='slab'; "
      "assert k[0]['k']==2 and k[0]['percolating'] and k[0]['P']==1.0 and k[0]['S']==0; "
      "assert k[2]['n_kparticles']==0 and k[2]['cluster_sizes']==[]; "
      "assert k[1]['cluster_sizes']==[[125,1]] and k[1]['percolating_axes']==[True]*3; "
      "assert f[1]['strain']==12.5 and len(f[1]['kcore'])==3; "
      "assert sum(s*c for s,c in f[1]['kneighbour'][0]['cluster_sizes'])==f[1]['kneighbour'][0]['n_kparticles']; "
      "s=d['summary']; assert s['n_samples']==2 and s['kneighbour'][0]['R']['mean']==" +
      std::string(frames[1].kneighbour[0].percolating ? "1.0" : "0.5") + "; print('ok')\" " + path.string();
  FILE* p = ::popen(check.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[4096] = {0};
  const std::size_t got = std::fread(buf, 1, sizeof buf - 1, p);
  ::pclose(p);
  EXPECT_EQ(std::string(buf, got), "ok\n");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace thicken::analysis
