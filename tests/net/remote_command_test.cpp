// The command lines the launcher uses to start a server on another host.
#include <gtest/gtest.h>

#include "remote_command.h"

namespace {

using gls::launcher::remote_argv;
using gls::launcher::shell_quote;
using Argv = std::vector<std::string>;

TEST(RemoteCommand, SshGetsOneQuotedShellCommand) {
  auto a = remote_argv("render1", {"/opt/glstream/bin/glstream", "server", "--set", "render.window_title=\"my wall\""}, "ssh");
  ASSERT_TRUE(a) << a.error().message;
  EXPECT_EQ(*a, (Argv{"ssh", "-T", "-o", "BatchMode=yes", "render1",
                      "exec /opt/glstream/bin/glstream server --set 'render.window_title=\"my wall\"'"}));
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
  EXPECT_EQ(shell_quote(""), "''");
}

TEST(RemoteCommand, SrunAndMpirunRunOneTaskOnTheHost) {
  auto s = remote_argv("node7", {"glstream", "server"}, "srun");
  ASSERT_TRUE(s);
  EXPECT_EQ(*s, (Argv{"srun", "--nodes=1", "--ntasks=1", "--nodelist=node7", "glstream", "server"}));
  auto m = remote_argv("node7", {"glstream", "server"}, "mpirun");
  ASSERT_TRUE(m);
  EXPECT_EQ(*m, (Argv{"mpirun", "-np", "1", "-host", "node7", "glstream", "server"}));
  auto bad = remote_argv("node7", {"glstream"}, "rsh");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("expected ssh, srun or mpirun"), std::string::npos);
}

TEST(RemoteCommand, LocalHostsRunDirectly) {
  EXPECT_TRUE(gls::launcher::is_local_host("localhost"));
  EXPECT_TRUE(gls::launcher::is_local_host(""));
  EXPECT_FALSE(gls::launcher::is_local_host("127.0.0.1")) << "an address is reached through ssh (tests use that)";
}

}  // namespace
