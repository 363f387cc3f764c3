// Which key a process uses: the order of command_authority.h, and the host
// key created once, private, whoever creates it first.
#include "procs/runtime/command_authority.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "procs/runtime/config.h"

namespace femservo {
namespace {

class CommandAuthorityTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/femservo_auth_XXXXXX";
    dir_ = mkdtemp(tmpl);
    setenv("XDG_STATE_HOME", dir_.c_str(), 1);
    unsetenv("FEMSERVO_KEY_FILE");
  }
  void TearDown() override {
    unsetenv("XDG_STATE_HOME");
    std::filesystem::remove_all(dir_);
  }
  static std::string Read(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static unsigned Mode(const std::string& path) {
    struct stat st {};
    stat(path.c_str(), &st);
    return st.st_mode & 07777;
  }
  std::string dir_;
};

TEST_F(CommandAuthorityTest, TheHostKeyIsCreatedOnceInAPrivateFolder) {
  EXPECT_EQ(HostKeyPath(), dir_ + "/femservo/command.key");
  const std::string path = EnsureHostKey();
  EXPECT_EQ(path, HostKeyPath());
  EXPECT_EQ(Mode(path), 0600u);
  EXPECT_EQ(Mode(dir_ + "/femservo"), 0700u);
  const std::string first = Read(path);
  EXPECT_EQ(first.size(), 65u);
  EXPECT_EQ(EnsureHostKey(), path);
  EXPECT_EQ(Read(path), first) << "a second call must keep the key";
  EXPECT_NO_THROW(CommandKey::LoadFile(path));
}

TEST_F(CommandAuthorityTest, ProcessesRacingToCreateItAgreeOnOneKey) {
  std::vector<std::thread> threads;
  std::vector<std::string> keys(8);
  for (size_t i = 0; i < keys.size(); ++i) {
    threads.emplace_back([&keys, i] { keys[i] = Read(EnsureHostKey()); });
  }
  for (std::thread& t : threads) t.join();
  for (const std::string& k : keys) EXPECT_EQ(k, keys[0]);
  EXPECT_EQ(keys[0].size(), 65u);
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir_ + "/femservo")) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1u) << "no temporary key may be left behind";
}

TEST_F(CommandAuthorityTest, CommandLineThenConfigThenEnvironmentThenHostKey) {
  EXPECT_EQ(ResolveKeyFile("/cli.key", "/config.key"), "/cli.key");
  EXPECT_EQ(ResolveKeyFile("", "/config.key"), "/config.key");
  setenv("FEMSERVO_KEY_FILE", "/env.key", 1);
  EXPECT_EQ(ResolveKeyFile("", ""), "/env.key");
  EXPECT_EQ(ResolveKeyFile("", "/config.key"), "/config.key");
  unsetenv("FEMSERVO_KEY_FILE");
  EXPECT_EQ(ResolveKeyFile("", ""), HostKeyPath());
}

TEST_F(CommandAuthorityTest, UnauthenticatedIsAChoiceAndAKeyIsTheDefault) {
  const CommandAuthority none = LoadCommandAuthority("", "", true);
  EXPECT_FALSE(none.key);
  EXPECT_NE(none.Describe().find("UNAUTHENTICATED"), std::string::npos);
  const CommandAuthority host = LoadCommandAuthority("", "", false);
  ASSERT_TRUE(host.key);
  EXPECT_EQ(host.key_file, HostKeyPath());
  EXPECT_THROW(LoadCommandAuthority(dir_ + "/missing.key", "", false), ConfigError);
}

}  // namespace
}  // namespace femservo
