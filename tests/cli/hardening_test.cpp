// The input classes of the reliability table (docs/reliability.md), each through the command a
// user runs: no input crashes (exit -1), hangs, exhausts memory or writes outside its folder;
// each is refused with exit code 2 and a message naming what was wrong.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_run.hpp"
#include "temp_dir.hpp"

namespace suffusion {
namespace {

using testing::Result;

Result run(const std::string& arguments) { return testing::run_cli(SUFFUSION_CLI, arguments); }

std::string repeated(const std::string& part, int times) {
  std::string text;
  for (int k = 0; k < times; ++k) text += part;
  return text;
}

void write(const std::filesystem::path& file, const std::string& text) { std::ofstream(file, std::ios::binary) << text; }

void expect_refused(const Result& r, const std::string& message) {
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
}

TEST(Hardening, DeepNestingIsRefusedNotAStackOverflow) {
  testing::TempDir dir;
  write(dir / "key.toml", "kind = \"element\"\nname = \"x\"\n" + repeated("a.", 60000) + "a = 1\n");
  write(dir / "header.toml", "kind = \"element\"\nname = \"x\"\n[" + repeated("a.", 60000) + "a]\n");
  expect_refused(run("check " + (dir / "key.toml").string()), "more than 16 dotted parts");
  expect_refused(run("check " + (dir / "header.toml").string()), "more than 16 dotted parts");
}

TEST(Hardening, FilesThatAreNotSceneFilesAreRefusedUnread) {
  testing::TempDir dir;
  expect_refused(run("check /dev/zero"), "is not a regular file");
  expect_refused(run("check " + dir.path().string()), "is a directory");
  write(dir / "huge.toml", std::string((1 << 20) + 10, '#'));
  expect_refused(run("check " + (dir / "huge.toml").string()), "the largest TOML file accepted");
}

TEST(Hardening, OutputsAreBoundedBeforeTheRunStarts) {
  testing::TempDir dir;
  write(dir / "rows.toml", "kind = \"element\"\nname = \"x\"\n[output]\ninterval = 1e-5\n");
  write(dir / "subnormal.toml", "kind = \"element\"\nname = \"x\"\n[output]\ninterval = 1e-320\n");
  for (const char* scene : {"rows.toml", "subnormal.toml"}) {
    expect_refused(run("check " + (dir / scene).string()), "rows (output.end_time / output.interval + 1); at most 1000000");
    expect_refused(run("predict " + (dir / scene).string() + " --out " + (dir / "x.h5").string()), "at most 1000000");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "x.h5"));
  std::string flood = "kind = \"element\"\nname = \"x\"\n";
  for (int k = 0; k < 40000; ++k) flood += "k" + std::to_string(k) + " = 1\n";
  write(dir / "flood.toml", flood);
  const Result r = run("check " + (dir / "flood.toml").string());
  expect_refused(r, "and 39950 more problems (the first 50 are shown)");
  EXPECT_LT(r.output.size(), 20000u);
}

TEST(Hardening, CheckRefusesWhatTheRunWouldRefuse) {
  testing::TempDir dir;
  write(dir / "params.toml", "kind = \"element\"\nname = \"x\"\nparameters = \"" + (dir / "none.toml").string() + "\"\n");
  expect_refused(run("check " + (dir / "params.toml").string()),
                 "key 'parameters' = \"" + (dir / "none.toml").string() + "\": the parameter file it names is refused");
  write(dir / "p_ref.toml", "kind = \"element_params\"\nname = \"p\"\n[provenance]\nsource = \"x\"\n[units]\ntime = \"s\"\n"
                            "velocity = \"m/s\"\nmass_loss = \"fraction\"\n[erosion]\np_ref = 1e308\n");
  expect_refused(run("check " + (dir / "p_ref.toml").string()), "key 'erosion.p_ref' = 1e+308 kPa: out of range");
  write(dir / "sweep.toml", "kind = \"sweep\"\nname = \"s\"\nscenes = \"" + (dir / "none-*.toml").string() +
                                "\"\nout_dir = \"" + (dir / "runs").string() + "\"\n");
  expect_refused(run("check " + (dir / "sweep.toml").string()), "no file matches scenes");
  write(dir / "tiny-e.toml", "kind = \"element\"\nname = \"x\"\n[sample]\nvoid_ratio = 1e-300\n");
  expect_refused(run("check " + (dir / "tiny-e.toml").string()), "key 'sample.void_ratio' = 1e-300: out of range");
}

TEST(Hardening, NoNameLeavesItsFolder) {
  testing::TempDir dir;
  const std::string escape = "../../escaped";
  write(dir / "fem.toml", "kind = \"fem\"\nname = \"" + escape + "\"\n");
  write(dir / "sweep.toml", "kind = \"sweep\"\nname = \"" + escape + "\"\nscenes = \"configs/scenes/rve/t1-d0-cp50.toml\"\n"
                            "out_dir = \"" + (dir / "runs").string() + "\"\n");
  write(dir / "params.toml", "kind = \"element_params\"\nname = \"" + escape + "\"\n");
  write(dir / "empty.toml", "kind = \"element\"\nname = \"\"\n");
  for (const char* scene : {"fem.toml", "sweep.toml", "params.toml", "empty.toml"}) {
    expect_refused(run("check " + (dir / scene).string()), "key 'name' = ");
  }
  expect_refused(run("fem " + (dir / "fem.toml").string()), "(the name becomes a file name)");
  EXPECT_FALSE(std::filesystem::exists("../escaped.h5"));
}

TEST(Hardening, MessagesNameTheUsersKeyAndEscapeControlCharacters) {
  testing::TempDir dir;
  write(dir / "q.toml", "kind = \"element\"\nname = \"x\"\n[stress]\ndeviatoric = 300\n");
  expect_refused(run("predict " + (dir / "q.toml").string() + " --out " + (dir / "q.h5").string()),
                 "key 'stress.deviatoric' = 300 kPa: accepted a stress ratio q/p' below the initial peak ratio M_p");
  write(dir / "nul.toml", std::string("kind = \"element\"\nname = \"x\"\n[permeability]\nlaw = \"a\\u0000b\\u001b[2J\"\n"));
  const Result r = run("check " + (dir / "nul.toml").string());
  expect_refused(r, "key 'permeability.law' = \"a\\0b\\x1b[2J\": not an accepted value");
  EXPECT_EQ(r.output.find('\x1b'), std::string::npos);
}

TEST(Hardening, ADamagedRunFileIsExitTwoNeverACrash) {
  testing::TempDir dir;
  const auto file = dir / "run.h5";
  ASSERT_EQ(run("-q predict configs/default.toml --out " + file.string()).exit_code, 0);
  std::ifstream in(file, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const std::size_t at : {std::size_t{0}, std::size_t{600}, bytes.size() / 2, bytes.size() - 1}) {
    std::string changed = bytes;
    changed[at] = static_cast<char>(changed[at] ^ 0x01);
    write(dir / "changed.h5", changed);
    expect_refused(run("info " + (dir / "changed.h5").string()), (dir / "changed.h5").string());
    expect_refused(run("export " + (dir / "changed.h5").string() + " --series"), "changed.h5");
  }
}

}  // namespace
}  // namespace suffusion
