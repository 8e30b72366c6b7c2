#include "export/Sha256.hpp"

#include <openssl/evp.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "core/Error.hpp"

namespace heatcover::out {
namespace {

struct MdCtxDeleter {
  void operator()(EVP_MD_CTX* c) const noexcept { EVP_MD_CTX_free(c); }
};
struct FileCloser {
  void operator()(FILE* f) const noexcept { std::fclose(f); }
};

std::string hex(const unsigned char* d, unsigned n) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (unsigned i = 0; i < n; ++i) {
    s += digits[d[i] >> 4];
    s += digits[d[i] & 15];
  }
  return s;
}

class Hasher {
 public:
  Hasher() : ctx_(EVP_MD_CTX_new()) {
    // A broken OpenSSL is the record's problem whichever stage hashes (explicit stage).
    if (!ctx_ || EVP_DigestInit_ex(ctx_.get(), EVP_sha256(), nullptr) != 1)
      fail(ExitCode::Internal, "record", "", "OpenSSL SHA-256 is not available");
  }
  void update(const void* data, size_t n) { EVP_DigestUpdate(ctx_.get(), data, n); }
  std::string final_hex() {
    unsigned char d[EVP_MAX_MD_SIZE];
    unsigned n = 0;
    EVP_DigestFinal_ex(ctx_.get(), d, &n);
    return hex(d, n);
  }

 private:
  std::unique_ptr<EVP_MD_CTX, MdCtxDeleter> ctx_;
};

}  // namespace

std::string sha256_file(const std::string& path) {
  std::unique_ptr<FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) fail(ExitCode::Input, path, "cannot open to compute its SHA-256");
  Hasher h;
  std::vector<unsigned char> buf(1 << 16);
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), f.get())) > 0) h.update(buf.data(), n);
  if (std::ferror(f.get())) fail(ExitCode::Input, path, "read error while computing its SHA-256");
  return h.final_hex();
}

std::string sha256_bytes(const std::string& bytes) {
  Hasher h;
  h.update(bytes.data(), bytes.size());
  return h.final_hex();
}

}  // namespace heatcover::out
