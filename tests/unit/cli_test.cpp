// The `glstream` command as a user meets it: exit codes, messages with file:line, the
// environment `run` gives the program, signals, and the private X server. Runs the
// built binary (GLSTREAM_BIN) as a child process; every wait has a timeout.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "glstream/gl_api.h"

namespace fs = std::filesystem;

namespace {

const std::string kBin = GLSTREAM_BIN;
const std::string kSource = GLS_SOURCE_DIR;
const std::string kLocal = kSource + "/configs/local.toml";

struct Outcome {
  int exit_code = -1;  // 128+N when killed by signal N
  std::string out, err;
};

// Runs glstream with `args`; `env` entries replace (or, with nullopt, remove) variables.
// `on_output` sees stdout as it arrives and may act on the running process.
Outcome run_glstream(const std::vector<std::string>& args,
                     const std::map<std::string, std::optional<std::string>>& env = {},
                     const std::function<void(pid_t, const std::string&)>& on_output = {},
                     const std::string& binary = kBin) {
  int out[2], err[2];
  EXPECT_EQ(pipe2(out, O_CLOEXEC), 0);
  EXPECT_EQ(pipe2(err, O_CLOEXEC), 0);
  std::vector<std::string> argv_s = {binary};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  pid_t pid = fork();
  if (pid == 0) {
    dup2(out[1], 1);
    dup2(err[1], 2);
    for (const auto& [k, v] : env) {
      if (v) setenv(k.c_str(), v->c_str(), 1);
      else unsetenv(k.c_str());
    }
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(126);
  }
  close(out[1]);
  close(err[1]);
  Outcome o;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  bool out_open = true, err_open = true;
  while (out_open || err_open) {
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      ADD_FAILURE() << "glstream did not finish within 60 s; killing it";
      kill(pid, SIGKILL);
      break;
    }
    pollfd p[2] = {{out_open ? out[0] : -1, POLLIN, 0}, {err_open ? err[0] : -1, POLLIN, 0}};
    if (poll(p, 2, static_cast<int>(left.count())) <= 0) continue;
    char buf[4096];
    for (int i = 0; i < 2; ++i) {
      if (!(p[i].revents & (POLLIN | POLLHUP))) continue;
      ssize_t n = read(p[i].fd, buf, sizeof buf);
      if (n <= 0) {
        (i == 0 ? out_open : err_open) = false;
        continue;
      }
      (i == 0 ? o.out : o.err).append(buf, n);
      if (i == 0 && on_output) on_output(pid, o.out);
    }
  }
  close(out[0]);
  close(err[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return o;
}

// A config file written for one test, removed afterwards.
class TempFile {
 public:
  explicit TempFile(const std::string& text, const std::string& suffix = ".toml") {
    static int counter = 0;
    path_ = fs::temp_directory_path() /
            ("glstream_cli_test_" + std::to_string(getpid()) + "_" + std::to_string(++counter) + suffix);
    std::ofstream(path_) << text;
  }
  ~TempFile() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string str() const { return path_.string(); }

 private:
  fs::path path_;
};

const std::map<std::string, std::optional<std::string>> kFakeDisplay = {{"DISPLAY", ":4242"}};

TEST(Cli, Version) {
  Outcome o = run_glstream({"--version"});
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_EQ(o.out, "glstream " GLSTREAM_VERSION "\n");
}

TEST(Cli, HelpForEverySubcommand) {
  for (std::vector<std::string> args : std::vector<std::vector<std::string>>{
           {"--help"}, {"run", "--help"}, {"spu", "--help"}, {"spu", "list", "--help"}, {"spu", "info", "--help"},
           {"config", "--help"}, {"config", "check", "--help"}}) {
    Outcome o = run_glstream(args);
    EXPECT_EQ(o.exit_code, 0) << args[0] << " " << args.back() << "\n" << o.err;
    EXPECT_NE(o.out.find("Usage:"), std::string::npos) << o.out;
  }
}

TEST(Cli, UsageErrorsExit2) {
  for (std::vector<std::string> args : std::vector<std::vector<std::string>>{
           {}, {"frobnicate"}, {"config"}, {"config", "check"}, {"run"}, {"spu", "info"}}) {
    Outcome o = run_glstream(args);
    EXPECT_EQ(o.exit_code, 2) << o.err;
    EXPECT_EQ(o.err.rfind("glstream: error: ", 0), 0u) << o.err;
  }
}

TEST(Cli, ProgramOptionsWithoutDashDashGetAHint) {
  Outcome o = run_glstream({"run", kLocal, "ls", "-l"}, kFakeDisplay);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("the program and its arguments go after --"), std::string::npos) << o.err;
}

TEST(Cli, ConfigCheckGoodFile) {
  Outcome o = run_glstream({"config", "check", kLocal});
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.out, kLocal + ": ok (1 node, 1 SPU)\n");
}

TEST(Cli, ConfigCheckSchemaErrorNamesFileAndLine) {
  TempFile bad("[[nodes]]\nname = 'app'\ncolour = 'red'\n  [[nodes.spus]]\n  spu = 'render'\n");
  Outcome o = run_glstream({"config", "check", bad.str()});
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_EQ(o.err, bad.str() + ":3: unknown node key 'colour' (expected name, kind, count, start_ranks, host, spus)\n");
  EXPECT_EQ(o.out, "");
}

TEST(Cli, ConfigCheckBadSpuOptionNamesFileAndLine) {
  TempFile bad("[[nodes]]\nname = 'app'\n  [[nodes.spus]]\n  spu = 'render'\n  bogus = 1\n");
  Outcome o = run_glstream({"config", "check", bad.str()});
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_EQ(o.err.rfind(bad.str() + ":5: SPU 'render' has no option 'bogus'", 0), 0u) << o.err;
}

TEST(Cli, ConfigCheckUnknownSpuNamesFileAndLine) {
  TempFile bad("[[nodes]]\nname = 'app'\n  [[nodes.spus]]\n  spu = 'nosuchspu'\n");
  Outcome o = run_glstream({"config", "check", bad.str()});
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_EQ(o.err.rfind(bad.str() + ":3: no SPU named 'nosuchspu'", 0), 0u) << o.err;
}

TEST(Cli, ConfigCheckBadOverride) {
  Outcome o = run_glstream({"config", "check", kLocal, "--set", "wireframe.x=1"});
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_EQ(o.err, "--set wireframe.x=1: no SPU 'wireframe' in " + kLocal + "\n");
  o = run_glstream({"config", "check", kLocal, "--set", "render.nosuchoption=3"});
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_EQ(o.err.rfind("--set: SPU 'render' has no option 'nosuchoption'", 0), 0u) << o.err;
}

TEST(Cli, ConfigCheckMissingFile) {
  Outcome o = run_glstream({"config", "check", "/nonexistent/glstream.toml"});
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_EQ(o.err.rfind("cannot read config /nonexistent/glstream.toml: No such file", 0), 0u) << o.err;
}

TEST(Cli, SpuList) {
  Outcome o = run_glstream({"spu", "list"});
  EXPECT_EQ(o.exit_code, 0) << o.err;
  for (const char* name : {"passthrough", "render"}) {
    std::regex line(std::string("(^|\n)") + name + " +[^\n]+\n +[^\n]*libglstream_spu_" + name + "\\.so\n");
    EXPECT_TRUE(std::regex_search(o.out, line)) << name << " missing from:\n" << o.out;
  }
}

TEST(Cli, SpuInfoPassthroughCountsSlots) {
  Outcome o = run_glstream({"spu", "info", "passthrough"});
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("name:    passthrough\n"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("super:   (none)\n"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("options: none\n"), std::string::npos) << o.out;
  std::string slots = "all " + std::to_string(GLS_FUNCTION_COUNT) + " dispatch slots passed to the child: " +
                      std::to_string(GLS_GL_FUNCTION_COUNT) + " GL commands (" +
                      std::to_string(GLS_GL_CORE_FUNCTION_COUNT) + " core, " +
                      std::to_string(GLS_GL_FUNCTION_COUNT - GLS_GL_CORE_FUNCTION_COUNT) + " extension)";
  EXPECT_NE(o.out.find(slots), std::string::npos) << o.out;
}

TEST(Cli, SpuInfoRenderShowsOptions) {
  Outcome o = run_glstream({"spu", "info", "render"});
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("options:\n  backend (enum"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("choices: "), std::string::npos) << o.out;
}

TEST(Cli, SpuInfoUnknown) {
  Outcome o = run_glstream({"spu", "info", "nosuchspu"});
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err.rfind("glstream: error: no SPU named 'nosuchspu'", 0), 0u) << o.err;
}

TEST(CliRun, PropagatesExitCode) {
  Outcome o = run_glstream({"run", kLocal, "--", "sh", "-c", "exit 7"}, kFakeDisplay);
  EXPECT_EQ(o.exit_code, 7) << o.err;
  EXPECT_EQ(o.err, "");
  o = run_glstream({"run", kLocal, "--", "true"}, kFakeDisplay);
  EXPECT_EQ(o.exit_code, 0) << o.err;
}

TEST(CliRun, KilledBySignalGives128PlusSignal) {
  Outcome o = run_glstream({"run", kLocal, "--", "sh", "-c", "kill -TERM $$"}, kFakeDisplay);
  EXPECT_EQ(o.exit_code, 128 + SIGTERM);
  EXPECT_NE(o.err.find("glstream: sh was killed by signal 15 (SIGTERM"), std::string::npos) << o.err;
}

TEST(CliRun, MissingProgram) {
  Outcome o = run_glstream({"run", kLocal, "--", "glstream-no-such-program", "x"}, kFakeDisplay);
  EXPECT_EQ(o.exit_code, 127);
  EXPECT_EQ(o.err, "glstream: error: cannot run 'glstream-no-such-program': No such file or directory\n");
}

TEST(CliRun, NoProgram) {
  Outcome o = run_glstream({"run", kLocal}, kFakeDisplay);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err.rfind("glstream: error: glstream run: no program given", 0), 0u) << o.err;
}

TEST(CliRun, BadOptionIsReportedBeforeTheAppStarts) {
  TempFile marker("", ".started");
  fs::remove(marker.str());
  Outcome o = run_glstream({"run", kLocal, "--set", "render.backend=nonsense", "--", "touch", marker.str()},
                           kFakeDisplay);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err.rfind("glstream: error: --set: SPU 'render' option 'backend': ", 0), 0u) << o.err;
  EXPECT_FALSE(fs::exists(marker.str()));
}

TEST(CliRun, SetsTheEnvironment) {
  const std::string script =
      "printf '%s\\n' \"$LD_PRELOAD\" \"$GLSTREAM_CONFIG\" \"$GLSTREAM_NODE\" \"$GLSTREAM_SET\" "
      "\"$GLSTREAM_SPU_PATH\" \"$DISPLAY\"";
  const fs::path bin_dir = fs::path(kBin).parent_path();
  const std::string lib_dir = (bin_dir.parent_path() / "lib/glstream").string();
  // Sanitizer builds preload ASan's runtime first (see launcher/run_command.cpp).
  const std::string runtime = GLS_SANITIZER_PRELOAD;
  const std::string preload = (runtime.empty() ? "" : runtime + ":") + lib_dir + "/libglstream_opengl.so:libm.so.6";
  fs::path cwd = fs::current_path();
  Outcome o = run_glstream({"run", "-v", kLocal, "--set", "render.backend=osmesa", "--set", "app.render.backend=auto",
                            "--", "sh", "-c", script},
                           {{"DISPLAY", ":4242"},
                            {"LD_PRELOAD", "libm.so.6"},
                            {"GLSTREAM_SPU_PATH", std::nullopt},
                            // An ASan-built glstream itself now starts with libm preloaded first.
                            {"ASAN_OPTIONS", runtime.empty() ? std::nullopt : std::optional<std::string>(
                                                                                  "verify_asan_link_order=0")}});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.out, preload + "\n" + kLocal + "\napp\n" +
                       "render.backend=osmesa\napp.render.backend=auto\n" + lib_dir + "/spu\n:4242\n");
  EXPECT_NE(o.err.find("glstream: GLSTREAM_NODE=app\n"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("glstream: LD_PRELOAD=" + preload + "\n"), std::string::npos)
      << o.err;
}

TEST(CliRun, RelativeConfigBecomesAbsolute) {
  // run from the source dir with a relative path: GLSTREAM_CONFIG must not depend on cwd
  Outcome o = run_glstream({"run", kLocal, "--", "sh", "-c", "cd / && printf %s \"$GLSTREAM_CONFIG\""}, kFakeDisplay);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.out, kLocal);
  EXPECT_TRUE(fs::path(o.out).is_absolute());
}

TEST(CliRun, AServerThatCannotStartIsNamedWithItsLog) {
  // The server's render cannot open the (fake) display: the launcher names the node, its
  // config line and shows the end of its log; the program never runs.
  TempFile cfg(
      "[[nodes]]\nname = 'app'\n  [[nodes.spus]]\n  spu = 'send'\n"
      "[[nodes]]\nname = 'wall'\nkind = 'server'\n  [[nodes.spus]]\n  spu = 'render'\n  backend = 'glx'\n"
      "[[edges]]\nfrom = 'app'\nto = 'wall'\n");
  Outcome o = run_glstream({"run", cfg.str(), "--", "sh", "-c", "echo ran"}, kFakeDisplay);
  EXPECT_EQ(o.exit_code, 127);
  EXPECT_EQ(o.out, "");
  EXPECT_NE(o.err.find("glstream: error: server node 'wall' (" + cfg.str() + ":5) exited with status 2 before it was ready"),
            std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find("cannot open X display ':4242'"), std::string::npos) << o.err;
}

TEST(CliRun, UnknownNode) {
  Outcome o = run_glstream({"run", kLocal, "--node", "other", "--", "true"}, kFakeDisplay);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err, "glstream: error: --node other: " + kLocal + " has no node of that name (its nodes: app)\n");
}

TEST(CliRun, MissingInterposerIsNamed) {
  // A copy of the binary in an empty prefix: it looks for <prefix>/lib/glstream.
  TempFile prefix("", ".prefix");
  fs::remove(prefix.str());
  fs::create_directories(prefix.str() + "/bin");
  fs::copy_file(kBin, prefix.str() + "/bin/glstream");
  const std::string spu_dir = (fs::path(kBin).parent_path().parent_path() / "lib/glstream/spu").string();
  Outcome o = run_glstream({"run", kLocal, "--", "true"}, {{"DISPLAY", ":4242"}, {"GLSTREAM_SPU_PATH", spu_dir}}, {},
                           prefix.str() + "/bin/glstream");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err.rfind("glstream: error: the interposer " + prefix.str() + "/lib/glstream/libglstream_opengl.so is missing", 0), 0u)
      << o.err;
}

TEST(CliRun, ForwardsSigtermToTheProgram) {
  // The program says "ready" once its trap is set; then the test signals glstream.
  bool sent = false;
  Outcome o = run_glstream(
      {"run", kLocal, "--", "sh", "-c", "trap 'exit 42' TERM; echo ready; while :; do sleep 0.05; done"}, kFakeDisplay,
      [&](pid_t pid, const std::string& out) {
        if (!sent && out.find("ready\n") != std::string::npos) {
          sent = true;
          kill(pid, SIGTERM);
        }
      });
  EXPECT_TRUE(sent);
  EXPECT_EQ(o.exit_code, 42) << o.err;
}

TEST(CliRun, StartsPrivateXvfbWithoutDisplay) {
  // The program checks that the display it got accepts connections (xdpyinfo-free: the
  // X socket exists), and prints its name.
  Outcome o = run_glstream({"run", kLocal, "--", "sh", "-c",
                            "n=${DISPLAY#:}; test -S /tmp/.X11-unix/X$n && printf %s \"$DISPLAY\""},
                           {{"DISPLAY", std::nullopt}});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_match(o.err, m, std::regex("glstream: no \\$DISPLAY; started Xvfb on (:[0-9]+)\n"))) << o.err;
  EXPECT_EQ(o.out, m[1].str());
  // Stopped afterwards: its socket is gone (Xvfb removes it when it exits on SIGTERM).
  EXPECT_FALSE(fs::exists("/tmp/.X11-unix/X" + m[1].str().substr(1)));
}

TEST(CliRun, XvfbThatCannotStartIsReported) {
  Outcome o = run_glstream({"run", kLocal, "--", "/bin/true"}, {{"DISPLAY", std::nullopt}, {"PATH", "/nonexistent"}});
  EXPECT_EQ(o.exit_code, 127);
  EXPECT_EQ(o.err,
            "glstream: error: cannot start a private X server: Xvfb exited before reporting a display; its output:\n"
            "glstream: error: cannot execute Xvfb: No such file or directory\n");
}

}  // namespace
