// Key files: what CommandKey::LoadFile refuses, and `femservo keygen`.
#include <fstream>

#include <sys/stat.h>

#include <gtest/gtest.h>

#include "procs/runtime/command_key.h"
#include "procs/runtime/config.h"
#include "tests/reliability/command_rig.h"

namespace femservo::testing {
namespace {

std::string WriteFile(const TempDir& dir, const std::string& name, const std::string& text, unsigned mode) {
  const std::string path = dir.File(name);
  std::ofstream(path) << text;
  chmod(path.c_str(), static_cast<mode_t>(mode));
  return path;
}

std::string LoadError(const std::string& path) {
  try {
    CommandKey::LoadFile(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(KeyFile, RefusesFilesOthersCanAccessNamingTheFileAndTheMode) {
  TempDir dir;
  const std::string hex(64, 'a');
  for (unsigned mode : {0640u, 0604u, 0644u, 0660u, 0602u, 0620u}) {
    const std::string path = WriteFile(dir, "k" + std::to_string(mode), hex, mode);
    const std::string err = LoadError(path);
    EXPECT_NE(err.find(path), std::string::npos) << err;
    char text[8];
    std::snprintf(text, sizeof(text), "%04o", mode);
    EXPECT_NE(err.find(std::string("mode ") + text), std::string::npos) << err;
  }
  EXPECT_EQ(LoadError(WriteFile(dir, "ok600", hex + "\n", 0600)), "");
  EXPECT_EQ(LoadError(WriteFile(dir, "ok400", hex, 0400)), "");
}

TEST(KeyFile, RefusesWrongFormatsMissingFilesAndDirectories) {
  TempDir dir;
  for (const std::string& text : {std::string(), std::string(63, 'a'), std::string(65, 'a'), std::string(64, 'x'),
                                  std::string(32, '0'), std::string(100, 'a')}) {
    const std::string path = WriteFile(dir, "bad", text, 0600);
    const std::string err = LoadError(path);
    EXPECT_NE(err.find(path), std::string::npos) << "'" << text << "': " << err;
    std::remove(path.c_str());
  }
  EXPECT_NE(LoadError(dir.File("none")).find("cannot open"), std::string::npos);
  mkdir(dir.File("d").c_str(), 0700);
  EXPECT_NE(LoadError(dir.File("d")).find("not a regular file"), std::string::npos);
  const std::string target = WriteFile(dir, "target", std::string(64, 'a'), 0600);
  symlink(target.c_str(), dir.File("link").c_str());
  EXPECT_NE(LoadError(dir.File("link")), "") << "a symlink could point anywhere: refused";
}

TEST(KeyFile, KeygenWritesALoadableKeyOfMode0600AndNeverOverwrites) {
  TempDir dir;
  const std::string path = dir.File("command.key");
  umask(0);  // even with a permissive umask
  TestProcess keygen({BinaryPath("femservo"), "keygen", path});
  ASSERT_EQ(keygen.Wait(20.0), 0) << keygen.output();
  umask(022);
  struct stat st {};
  ASSERT_EQ(stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  EXPECT_EQ(st.st_size, 65);
  EXPECT_EQ(LoadError(path), "");
  const std::string first((std::istreambuf_iterator<char>(std::ifstream(path).rdbuf())), std::istreambuf_iterator<char>());

  TestProcess again({BinaryPath("femservo"), "keygen", path});
  EXPECT_EQ(again.Wait(20.0), 1) << again.output();
  EXPECT_NE(again.output().find(path), std::string::npos) << again.output();
  const std::string second((std::istreambuf_iterator<char>(std::ifstream(path).rdbuf())), std::istreambuf_iterator<char>());
  EXPECT_EQ(first, second);
}

}  // namespace
}  // namespace femservo::testing
