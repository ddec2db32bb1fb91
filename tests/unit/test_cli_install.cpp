// The program is relocatable: `cmake --install` of this build into a scratch prefix, then the
// installed program is run from / with the source tree and the build tree hidden (an empty
// tmpfs mounted over each in a private mount namespace, `unshare -rm`), so that any path of
// either, compiled in or found relative to the working directory, fails to open. `check`,
// `compile`, `eval` and `reproduce bird-leg` must work and print what the build tree's program
// prints, and a reproduction's figures must be drawn by the installed plot_figures.py.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int status_of(int raw) { return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1; }

// text without its lines that start with prefix (the run time a reproduction prints)
std::string without_lines(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line))
    if (line.rfind(prefix, 0) != 0) out += line + "\n";
  return out;
}

class Installed : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string tmpl = (fs::temp_directory_path() / "sinew-install-XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    tmp_ = tmpl;
    fs::create_directories(tmp_ / "work");
    // a user's spec, outside both trees
    fs::copy_file(fs::path(SINEW_SOURCE_DIR) / "specs" / "double_pendulum_plus.yaml",
                  tmp_ / "work" / "double_pendulum_plus.yaml");
    const std::string cmd = "cmake --install " + quote(SINEW_BINARY_DIR) + " --prefix " +
                            quote((tmp_ / "prefix").string()) + " >" +
                            quote((tmp_ / "install.log").string()) + " 2>&1";
    install_status_ = status_of(std::system(cmd.c_str()));
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }

  void SetUp() override {
    ASSERT_EQ(install_status_, 0) << read_file(tmp_ / "install.log");
    if (std::system("unshare -rm true >/dev/null 2>&1") != 0)
      GTEST_SKIP() << "unshare -rm (user and mount namespaces) is not allowed here: cannot hide "
                      "the source tree from the installed program";
  }

  // Runs `sinew args` of the installed program from /, the two trees hidden; returns the
  // exit status, stdout in out and stderr in err.
  static int installed(const std::string& args, std::string& out, std::string& err) {
    std::string hide = "mount -t tmpfs none " + quote(SINEW_SOURCE_DIR);
    const std::string bin = fs::weakly_canonical(SINEW_BINARY_DIR).string();
    const std::string src = fs::weakly_canonical(SINEW_SOURCE_DIR).string();
    if (bin.rfind(src + "/", 0) != 0) hide += " && mount -t tmpfs none " + quote(bin);
    const std::string inner = hide + " && cd / && env HOME=" + quote((tmp_ / "home").string()) +
                              " XDG_CACHE_HOME=" + quote((tmp_ / "cache").string()) + " " +
                              quote((tmp_ / "prefix" / "bin" / "sinew").string()) + " " + args;
    return run("unshare -rm sh -c " + quote(inner), out, err);
  }
  // The same with the build tree's program, from the source tree.
  static int built(const std::string& args, std::string& out, std::string& err) {
    return run("cd " + quote(SINEW_SOURCE_DIR) + " && XDG_CACHE_HOME=" +
                   quote(SINEW_TEST_CACHE_DIR) + " " + quote(SINEW_SINEW_EXE) + " " + args,
               out, err);
  }
  static int run(const std::string& cmd, std::string& out, std::string& err) {
    const fs::path o = tmp_ / "stdout.txt", e = tmp_ / "stderr.txt";
    const std::string redirected = cmd + " >" + quote(o.string()) + " 2>" + quote(e.string());
    const int status = status_of(std::system(redirected.c_str()));
    out = read_file(o);
    err = read_file(e);
    return status;
  }
  static std::string work(const std::string& name) {
    return quote((tmp_ / "work" / name).string());
  }

  static fs::path tmp_;
  static int install_status_;
};
fs::path Installed::tmp_;
int Installed::install_status_ = -1;

TEST_F(Installed, InstallsTheProgramRuntimeHeadersAndFiles) {
  const fs::path p = tmp_ / "prefix";
  for (const char* f : {"bin/sinew", "lib/libsinew_runtime.a", "include/sinew/runtime/sinew_abi.h",
                        "include/sinew/runtime/kernel_model.h", "share/sinew/specs/quail_leg.yaml",
                        "share/sinew/examples/plot_figures.py"})
    EXPECT_TRUE(fs::is_regular_file(p / f)) << f;
}

TEST_F(Installed, HidingTheSourceTreeWorks) {
  // the check itself: under the mount the source tree's files are gone
  std::string out, err;
  const std::string spec = (fs::path(SINEW_SOURCE_DIR) / "specs" / "quail_leg.yaml").string();
  EXPECT_NE(installed("check " + quote(spec), out, err), 0) << out << err;
}

TEST_F(Installed, CheckCompileAndEvalAUsersSpec) {
  std::string out, err, ref, ref_err;
  ASSERT_EQ(installed("check " + work("double_pendulum_plus.yaml"), out, err), 0) << err;
  ASSERT_EQ(built("check " + work("double_pendulum_plus.yaml"), ref, ref_err), 0) << ref_err;
  EXPECT_EQ(out, ref);

  const std::string dir = (tmp_ / "compiled").string();
  const std::string spec = work("double_pendulum_plus.yaml");
  ASSERT_EQ(installed("compile " + spec + " -o " + quote(dir), out, err), 0) << err;
  EXPECT_EQ(read_file(fs::path(dir) / "double_pendulum_plus" / "double_pendulum_plus.cpp"),
            read_file(fs::path(SINEW_SOURCE_DIR) / "generated" / "double_pendulum_plus" /
                      "double_pendulum_plus.cpp"));

  const std::string eval = "eval " + spec + " potential --q 0.1,0.2 --json";
  ASSERT_EQ(installed(eval, out, err), 0) << err;
  ASSERT_EQ(built(eval, ref, ref_err), 0) << ref_err;
  EXPECT_EQ(out, ref);
  EXPECT_NE(out.find("\"value\""), std::string::npos) << out;
}

TEST_F(Installed, ReproducesTheBirdLeg) {
  std::string out, err, ref, ref_err;
  const std::string json = (tmp_ / "bird-leg.json").string(), csv = (tmp_ / "bird-leg").string();
  fs::create_directories(csv);
  ASSERT_EQ(
      installed("reproduce bird-leg --no-plots --json " + quote(json) + " --out " + quote(csv), out,
                err),
      0)
      << err;
  const std::string ref_json = (tmp_ / "bird-leg-built.json").string();
  ASSERT_EQ(built("reproduce bird-leg --no-plots --json " + quote(ref_json), ref, ref_err), 0)
      << ref_err;
  EXPECT_EQ(without_lines(out, "analyses: "), without_lines(ref, "analyses: "));
  EXPECT_NE(out.find("analyses: "), std::string::npos) << out;
  EXPECT_EQ(read_file(json), read_file(ref_json));
  EXPECT_TRUE(fs::exists(fs::path(csv) / "figures.json"));
}

// The figures are drawn by the installed examples/plot_figures.py (the four-bar's three
// figures: the bird leg's thirty take seconds).
TEST_F(Installed, DrawsFiguresWithTheInstalledScript) {
  std::string out, err;
  const std::string figs = (tmp_ / "four-bar").string();
  fs::create_directories(figs);
  ASSERT_EQ(installed("reproduce four-bar-kinematics --out " + quote(figs), out, err), 0) << err;
  int png = 0;
  for (const auto& e : fs::directory_iterator(figs)) png += e.path().extension() == ".png";
  EXPECT_EQ(png, 3) << "figures not drawn: " << err;
}

}  // namespace
