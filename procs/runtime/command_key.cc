// CommandKey with libsodium (built when libsodium is found; see
// command_key_unavailable.cc otherwise).
#include "procs/runtime/command_key.h"

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include "procs/runtime/config.h"

namespace femservo {
namespace {

static_assert(CommandKey::kKeySize == crypto_auth_hmacsha256_KEYBYTES, "HMAC-SHA256 key size");
static_assert(CommandKey::kMacSize == crypto_auth_hmacsha256_BYTES, "HMAC-SHA256 size");

void InitSodium() {
  // Thread-safe and idempotent; fails only when the CSPRNG cannot be opened.
  if (sodium_init() < 0) throw std::runtime_error("libsodium could not be initialised");
}

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string ModeText(mode_t mode) {
  char text[8];
  std::snprintf(text, sizeof(text), "%04o", static_cast<unsigned>(mode & 07777));
  return text;
}

}  // namespace

bool CommandAuthAvailable() { return true; }

CommandKey CommandKey::Parse(const std::string& contents) {
  CommandKey key;
  if (contents.size() == kKeySize) {
    bool all_hex = true;
    for (char c : contents) all_hex = all_hex && HexValue(c) >= 0;
    // 32 hex digits are half a key typed by hand, not 32 random bytes.
    if (all_hex) throw std::invalid_argument("32 hex characters: a key is 64 hex characters (or 32 raw bytes)");
    std::memcpy(key.key_.data(), contents.data(), kKeySize);
    return key;
  }
  std::string hex = contents;
  if (hex.size() >= 2 && hex.compare(hex.size() - 2, 2, "\r\n") == 0) hex.resize(hex.size() - 2);
  else if (!hex.empty() && hex.back() == '\n') hex.pop_back();
  if (hex.size() != 2 * kKeySize) {
    throw std::invalid_argument("wrong size: " + std::to_string(contents.size()) +
                                " bytes (expected 64 hex characters and an optional newline, or 32 raw bytes)");
  }
  for (size_t i = 0; i < kKeySize; ++i) {
    const int hi = HexValue(hex[2 * i]), lo = HexValue(hex[2 * i + 1]);
    if (hi < 0 || lo < 0) throw std::invalid_argument("not hexadecimal at character " + std::to_string(2 * i + (hi < 0 ? 0 : 1)));
    key.key_[i] = static_cast<uint8_t>(16 * hi + lo);
  }
  sodium_memzero(hex.data(), hex.size());
  return key;
}

CommandKey CommandKey::LoadFile(const std::string& path) {
  InitSodium();
  const std::string where = "key file " + path;
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) throw ConfigError("key_file", where + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    close(fd);
    throw ConfigError("key_file", where + ": not a regular file");
  }
  if ((st.st_mode & 077) != 0) {
    close(fd);
    throw ConfigError("key_file", where + " is accessible by group or others (mode " + ModeText(st.st_mode) +
                                      "); run: chmod 600 " + path);
  }
  std::string contents(256, '\0');
  size_t got = 0;
  while (got < contents.size()) {
    const ssize_t n = read(fd, &contents[got], contents.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += static_cast<size_t>(n);
  }
  close(fd);
  contents.resize(got);
  try {
    CommandKey key = Parse(contents);
    sodium_memzero(contents.data(), contents.size());
    return key;
  } catch (const std::invalid_argument& e) {
    sodium_memzero(contents.data(), contents.size());
    throw ConfigError("key_file", where + ": " + e.what());
  }
}

CommandKey CommandKey::Generate() {
  InitSodium();
  CommandKey key;
  crypto_auth_hmacsha256_keygen(key.key_.data());
  return key;
}

void CommandKey::SaveNew(const std::string& path) const {
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0600);
  if (fd < 0) throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
  char hex[2 * kKeySize + 2];
  sodium_bin2hex(hex, sizeof(hex), key_.data(), kKeySize);
  hex[2 * kKeySize] = '\n';
  // O_CREAT applies the umask, which can only remove bits: set 0600 exactly.
  const bool ok = fchmod(fd, 0600) == 0 && write(fd, hex, 2 * kKeySize + 1) == static_cast<ssize_t>(2 * kKeySize + 1) &&
                  fsync(fd) == 0;
  sodium_memzero(hex, sizeof(hex));
  close(fd);
  if (!ok) {
    unlink(path.c_str());
    throw std::runtime_error("cannot write " + path);
  }
}

CommandKey::Mac CommandKey::Compute(const void* data, size_t size) const {
  Mac mac{};
  crypto_auth_hmacsha256(mac.data(), static_cast<const unsigned char*>(data), size, key_.data());
  return mac;
}

bool CommandKey::Verify(const void* data, size_t size, const uint8_t* mac) const {
  return crypto_auth_hmacsha256_verify(mac, static_cast<const unsigned char*>(data), size, key_.data()) == 0;
}

CommandKey::~CommandKey() { sodium_memzero(key_.data(), key_.size()); }

}  // namespace femservo
