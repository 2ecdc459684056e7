#include "transport/message_auth.h"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "core/bounded_file.h"

namespace augtask {
namespace {

static_assert(kAuthKeyBytes == crypto_auth_KEYBYTES, "libsodium's crypto_auth key size");
static_assert(kAuthTagBytes == crypto_auth_BYTES, "libsodium's crypto_auth tag size");

[[noreturn]] void KeyError(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": auth key: " + what +
                           " (make one with: head -c 32 /dev/urandom > " + path + "; chmod 600 " +
                           path + ")");
}

void InitSodium() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium: sodium_init failed");
}

}  // namespace

MessageAuth::~MessageAuth() { sodium_memzero(&keyed_, sizeof keyed_); }

MessageAuth::MessageAuth(const MessageAuth& other) : enabled_(other.enabled_) {
  std::memcpy(&keyed_, &other.keyed_, sizeof keyed_);
}

MessageAuth& MessageAuth::operator=(const MessageAuth& other) {
  enabled_ = other.enabled_;
  std::memcpy(&keyed_, &other.keyed_, sizeof keyed_);
  return *this;
}

MessageAuth MessageAuth::FromKey(const uint8_t* key) {
  InitSodium();
  MessageAuth auth;
  crypto_auth_hmacsha512256_init(&auth.keyed_, key, kAuthKeyBytes);
  auth.enabled_ = true;
  return auth;
}

MessageAuth MessageAuth::FromKeyFile(const std::string& path) {
  // Without blocking (a FIFO), regular files only, bounded (core/bounded_file.h).
  int fd = -1;
  try {
    fd = OpenBoundedFile(path, kMaxKeyFileBytes, "key file");
  } catch (const std::runtime_error& e) {
    KeyError(path, std::string(e.what()).substr(path.size() + 2));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || (st.st_mode & (S_IRWXG | S_IRWXO)) != 0) {
    ::close(fd);
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    KeyError(path, std::string("permissions ") + mode +
                       " let the group or other users use it (a shared secret must be readable "
                       "by its owner only)");
  }
  uint8_t key[kAuthKeyBytes + 1] = {};
  ssize_t total = 0;
  for (;;) {
    const ssize_t got = ::read(fd, key + total, sizeof key - static_cast<size_t>(total));
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      const int err = errno;
      ::close(fd);
      KeyError(path, std::string("cannot read: ") + std::strerror(err));
    }
    if (got == 0 || (total += got) == static_cast<ssize_t>(sizeof key)) break;
  }
  ::close(fd);
  if (total != kAuthKeyBytes) {
    sodium_memzero(key, sizeof key);
    KeyError(path, total > kAuthKeyBytes ? "longer than 32 bytes (a key is exactly 32 random bytes)"
                                         : "is " + std::to_string(total) +
                                               " bytes long (a key is exactly 32 random bytes)");
  }
  InitSodium();
  if (sodium_is_zero(key, kAuthKeyBytes)) KeyError(path, "all 32 bytes are zero");
  MessageAuth auth = FromKey(key);
  sodium_memzero(key, sizeof key);
  return auth;
}

void MessageAuth::Tag(const uint8_t* data, uint32_t size, uint8_t* tag) const noexcept {
  crypto_auth_hmacsha512256_state st;
  std::memcpy(&st, &keyed_, sizeof st);
  crypto_auth_hmacsha512256_update(&st, data, size);
  crypto_auth_hmacsha512256_final(&st, tag);
  sodium_memzero(&st, sizeof st);
}

void MessageAuth::Sign(uint8_t* encoded, int size) const noexcept {
  if (!enabled_ || size < kAuthTagBytes) return;
  uint8_t* tag_field = encoded + size - kAuthTagBytes;
  std::memset(tag_field, 0, kAuthTagBytes);  // whatever the field held
  uint8_t tag[kAuthTagBytes];
  Tag(encoded, static_cast<uint32_t>(size), tag);
  std::memcpy(tag_field, tag, sizeof tag);
}

bool MessageAuth::Verify(const void* data, uint32_t size, uint8_t* scratch,
                         int capacity) const noexcept {
  if (!enabled_) return true;
  if (size < static_cast<uint32_t>(kAuthTagBytes) || size > static_cast<uint32_t>(capacity)) {
    return false;
  }
  std::memcpy(scratch, data, size);
  uint8_t* tag_field = scratch + size - kAuthTagBytes;
  uint8_t tag[kAuthTagBytes];
  std::memcpy(tag, tag_field, sizeof tag);
  std::memset(tag_field, 0, kAuthTagBytes);
  uint8_t expected[kAuthTagBytes];
  Tag(scratch, size, expected);
  return crypto_verify_32(tag, expected) == 0;  // constant time
}

}  // namespace augtask
