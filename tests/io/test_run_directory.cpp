// Run directories: removed when the run throws before commit, kept after,
// with the resolved scene and run.json; reopen for resume.
#include <gtest/gtest.h>
#include <unistd.h>

#include <regex>
#include <sstream>

#include "io/run_directory.hpp"
#include "test_support.hpp"

namespace biofsi::io {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

Scene good_scene() { return Scene::load(testing::channel_schema(), testing::source_dir() / "scenes" / "channel.ini"); }

TEST(RunDirectory, CreatesSceneFolderWithTimestampIdResolvedSceneAndRunJson) {
  TempDir results;
  const Scene scene = good_scene();
  RunDirectory run = RunDirectory::create(results.path(), scene, {"abc1234", "Release", 3});
  EXPECT_EQ(run.root().parent_path(), results.path() / "channel");
  EXPECT_TRUE(std::regex_match(run.run_id(), std::regex(R"(\d{8}-\d{6})"))) << run.run_id();
  EXPECT_EQ(run.path("probes.csv"), run.root() / "probes.csv");
  // scene.ini is the resolved scene and loads back to the same values.
  const Scene back = Scene::load(testing::channel_schema(), run.path("scene.ini"));
  const SceneSchema schema = testing::channel_schema();
  for (const auto& spec : schema.keys()) EXPECT_EQ(back.value_text(spec.key), scene.value_text(spec.key)) << spec.key;
  const std::string json = testing::read_text(run.path("run.json"));
  const std::vector<std::string> fields = {"\"git_revision\": \"abc1234\"",
                                           "\"build_type\": \"Release\"",
                                           "\"threads\": 3",
                                           "\"status\": \"running\"",
                                           "\"host\": \"",
                                           "\"cpu\": \"",
                                           "\"start_time\": \"",
                                           "\"scene\": \"channel\""};
  for (const auto& field : fields) EXPECT_NE(json.find(field), std::string::npos) << field << " in\n" << json;
  run.close(RunOutcome::finished);
  const std::string closed = testing::read_text(run.path("run.json"));
  EXPECT_NE(closed.find("\"status\": \"finished\""), std::string::npos) << closed;
  EXPECT_NE(closed.find("\"wall_time_s\": "), std::string::npos) << closed;
  EXPECT_NE(closed.find("\"end_time\": \""), std::string::npos) << closed;
  EXPECT_THROW(run.close(RunOutcome::finished), std::logic_error);
}

TEST(RunDirectory, RemovedWhenTheRunThrowsBeforeCommit) {
  TempDir results;
  fs::path root;
  EXPECT_THROW(
      {
        RunDirectory run = RunDirectory::create(results.path(), good_scene());
        root = run.root();
        EXPECT_TRUE(fs::exists(root / "scene.ini"));
        throw std::runtime_error("setup failed");
      },
      std::runtime_error);
  EXPECT_FALSE(fs::exists(root));
  EXPECT_FALSE(fs::exists(results / "channel"));  // the scene folder it made is gone too
}

TEST(RunDirectory, KeptAfterCommitAndMarkedFailedIfNeverClosed) {
  TempDir results;
  fs::path root;
  EXPECT_THROW(
      {
        RunDirectory run = RunDirectory::create(results.path(), good_scene());
        root = run.root();
        testing::write_text(run.path("probes.csv"), "t,u\n0,0\n");
        run.commit();
        throw std::runtime_error("diverged");
      },
      std::runtime_error);
  ASSERT_TRUE(fs::exists(root / "probes.csv"));
  EXPECT_NE(testing::read_text(root / "run.json").find("\"status\": \"failed: ended without close()\""),
            std::string::npos);
}

TEST(RunDirectory, StatusTextForUnstableAndFailedRuns) {
  TempDir results;
  {
    RunDirectory run = RunDirectory::create(results.path(), good_scene(), {}, "unstable-run");
    run.close(RunOutcome::unstable, "NaN in density at step 1200");
  }
  {
    RunDirectory run = RunDirectory::create(results.path(), good_scene(), {}, "failed-run");
    run.close(RunOutcome::failed, "quote \" and\nnewline");
  }
  EXPECT_NE(testing::read_text(results / "channel/unstable-run/run.json")
                .find("\"status\": \"unstable: NaN in density at step 1200\""),
            std::string::npos);
  EXPECT_NE(testing::read_text(results / "channel/failed-run/run.json")
                .find(R"("status": "failed: quote \" and\u000anewline")"),
            std::string::npos);
}

TEST(RunDirectory, SecondRunInTheSameSecondGetsASuffix) {
  TempDir results;
  RunDirectory a = RunDirectory::create(results.path(), good_scene());
  RunDirectory b = RunDirectory::create(results.path(), good_scene());
  RunDirectory c = RunDirectory::create(results.path(), good_scene());
  // Unless the clock ticked between them, b and c carry suffixes -2 and -3.
  if (b.run_id().substr(0, 15) == a.run_id()) {
    EXPECT_EQ(b.run_id(), a.run_id() + "-2");
  }
  EXPECT_NE(a.root(), b.root());
  EXPECT_NE(b.root(), c.root());
  a.commit(), b.commit(), c.commit();
}

TEST(RunDirectory, GivenRunIdMustBeNewAndPlain) {
  TempDir results;
  RunDirectory a = RunDirectory::create(results.path(), good_scene(), {}, "baseline");
  a.commit();
  EXPECT_EQ(a.run_id(), "baseline");
  EXPECT_THROW(RunDirectory::create(results.path(), good_scene(), {}, "baseline"), std::runtime_error);
  EXPECT_THROW(RunDirectory::create(results.path(), good_scene(), {}, "../escape"), std::invalid_argument);
  EXPECT_TRUE(fs::exists(a.root() / "scene.ini"));  // the failed second create did not touch it
}

TEST(RunDirectory, ReopenForResumeKeepsFieldsAndAddsWallTime) {
  TempDir results;
  fs::path root;
  {
    RunDirectory run = RunDirectory::create(results.path(), good_scene(), {"rev1", "Debug", 2}, "r");
    root = run.root();
    run.close(RunOutcome::unstable, "stopped");
  }
  const std::string before = testing::read_text(root / "run.json");
  const double wall_before = std::stod(before.substr(before.find("\"wall_time_s\": ") + 15));
  {
    RunDirectory again = RunDirectory::reopen(root, RunLock(root));
    EXPECT_THROW(RunLock{root}, RunFolderInUse);  // the folder has its owner
    EXPECT_EQ(again.run_id(), "r");
    EXPECT_TRUE(again.committed());
    const std::string running = testing::read_text(root / "run.json");
    EXPECT_NE(running.find("\"status\": \"running\""), std::string::npos);
    EXPECT_NE(running.find("\"resumed\": \""), std::string::npos);
    EXPECT_NE(running.find("\"resumed_cpu\": \""), std::string::npos);
    EXPECT_NE(running.find("\"git_revision\": \"rev1\""), std::string::npos);
    again.close(RunOutcome::finished);
  }
  const std::string after = testing::read_text(root / "run.json");
  EXPECT_NE(after.find("\"status\": \"finished\""), std::string::npos);
  EXPECT_GE(std::stod(after.substr(after.find("\"wall_time_s\": ") + 15)), wall_before);
  EXPECT_TRUE(fs::exists(root / "scene.ini"));
  const fs::path nope = results.path() / "channel" / "nope";
  EXPECT_THROW(RunDirectory::reopen(nope, RunLock(nope)), std::runtime_error);
}

// One process owns a run folder; its lock goes with the RunDirectory, not with the folder.
TEST(RunDirectory, IsLockedWhileItLives) {
  TempDir results;
  fs::path root;
  {
    RunDirectory run = RunDirectory::create(results.path(), good_scene(), {"rev1", "Debug", 2}, "r");
    root = run.root();
    try {
      RunLock second(root);
      ADD_FAILURE() << "a second lock on a live run folder was granted";
    } catch (const RunFolderInUse& e) {
      EXPECT_NE(std::string(e.what()).find("is in use by process " + std::to_string(::getpid())), std::string::npos)
          << e.what();
    }
    run.close(RunOutcome::finished);
  }
  EXPECT_NO_THROW(RunLock{root});
}

// The CPU model of run.json, from the first "model name" line of /proc/cpuinfo's text.
TEST(RunDirectory, ReadsTheCpuModelFromCpuinfo) {
  std::istringstream intel(
      "processor\t: 0\nvendor_id\t: GenuineIntel\nmodel name\t: Intel(R) Xeon(R) Processor @ 2.80GHz\n"
      "processor\t: 1\nmodel name\t: other\n");
  EXPECT_EQ(cpu_model(intel), "Intel(R) Xeon(R) Processor @ 2.80GHz");
  std::istringstream amd("processor : 0\nmodel name :   AMD EPYC  \r\n");
  EXPECT_EQ(cpu_model(amd), "AMD EPYC");
  std::istringstream none("processor\t: 0\nmodel\t: 85\nmodel name\t:\n");
  EXPECT_EQ(cpu_model(none), "unknown");
}

}  // namespace
}  // namespace biofsi::io
