#pragma once
/// @file
/// The shared secret that authenticates GRIPPER_CMD (issue 9, command
/// authority), and HMAC-SHA256 with it (libsodium's crypto_auth_hmacsha256).
///
/// Key file format: exactly 32 bytes of key, either raw (a 32-byte file) or
/// as 64 hexadecimal characters (upper or lower case) optionally followed by
/// one newline ("\n" or "\r\n"). Nothing else is accepted. The file must be a
/// regular file that neither its group nor others may read or write (mode
/// 0600 or 0400): a readable key is as good as none. `femservo keygen FILE`
/// writes a new random key in hex with mode 0600.
///
///   const CommandKey key = CommandKey::LoadFile("/etc/femservo/command.key");
///   const CommandKey::Mac mac = key.Compute(bytes, size);
///   bool ok = key.Verify(bytes, size, mac.data());   // constant time

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace femservo {

class CommandKey {
 public:
  static constexpr size_t kKeySize = 32;
  static constexpr size_t kMacSize = 32;
  using Mac = std::array<uint8_t, kMacSize>;

  /// Reads a key file. Throws ConfigError (key "key_file", the message names
  /// the file) when it is missing, not a regular file, readable or writable by
  /// group or others, or not in the format above.
  static CommandKey LoadFile(const std::string& path);
  /// Parses the contents of a key file (format above). Throws
  /// std::invalid_argument saying what is wrong (never echoing the key).
  static CommandKey Parse(const std::string& contents);
  /// A new key from the system's CSPRNG.
  static CommandKey Generate();
  /// Writes the key as 64 hex chars and a newline to a new file of mode 0600.
  /// Throws std::runtime_error naming the file when it exists or cannot be written.
  void SaveNew(const std::string& path) const;

  /// HMAC-SHA256 of `data` with this key.
  Mac Compute(const void* data, size_t size) const;
  /// True when `mac` (kMacSize bytes) is the HMAC of `data`; constant time in the mac.
  bool Verify(const void* data, size_t size, const uint8_t* mac) const;

  ~CommandKey();  ///< wipes the key from memory
  CommandKey(const CommandKey& other) = default;
  CommandKey& operator=(const CommandKey& other) = default;

 private:
  CommandKey() = default;
  std::array<uint8_t, kKeySize> key_{};
};

/// True when this build has libsodium (otherwise every function above throws).
bool CommandAuthAvailable();

}  // namespace femservo
