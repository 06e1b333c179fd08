#include "idl/transport/dds_log.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <deque>
#include <mutex>

#include <dds/dds.h>
#include <dds/ddsrt/log.h>

namespace aero::transport::dds_log {

namespace {

constexpr std::size_t kKept = 64;

struct Store {
  std::mutex mutex;
  std::deque<std::string> messages;  // the last kKept
  Mark next = 0;                     // sequence number of the next message
};

Store& store() {
  static Store s;
  return s;
}

// One line: the message without surrounding blanks, inner line breaks (e.g. OpenSSL's error
// stack in a certificate error) as spaces.
std::string trimmed(const char* text, std::size_t n) {
  std::string s;
  s.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const char c = text[i] == '\n' || text[i] == '\r' || text[i] == '\t' ? ' ' : text[i];
    if (c != ' ' || s.empty() || s.back() != ' ') s.push_back(c);
  }
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  std::size_t b = 0;
  while (b < s.size() && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  return s.substr(b);
}

// Cyclone calls this for every error and warning (any thread). As Cyclone's default sink: the
// header and message to stderr, flushed.
void sink(void*, const dds_log_data_t* data) {
  std::fwrite(data->message - data->hdrsize, 1, data->hdrsize + data->size + 1, stderr);
  std::fflush(stderr);
  Store& s = store();
  const std::lock_guard<std::mutex> lock(s.mutex);
  s.messages.push_back(trimmed(data->message, data->size));
  if (s.messages.size() > kKept) s.messages.pop_front();
  ++s.next;
}

bool about_security(const std::string& m) {
  std::string l(m.size(), ' ');
  std::transform(m.begin(), m.end(), l.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* w : {"secur", "certificat", "permission", "governance", "identity", "handshake", "authenticat",
                        "access control", "crypto", "plugin", "not allowed"})
    if (l.find(w) != std::string::npos) return true;
  return false;
}

// Each distinct message once, in order of first appearance.
std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (std::find(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(i), v[i]) == v.begin() + static_cast<std::ptrdiff_t>(i))
      out += (out.empty() ? "" : "; ") + v[i];
  return out;
}

}  // namespace

Mark mark() {
  static std::once_flag installed;
  std::call_once(installed, [] { dds_set_log_sink(&sink, nullptr); });
  Store& s = store();
  const std::lock_guard<std::mutex> lock(s.mutex);
  return s.next;
}

std::vector<std::string> since(Mark m) {
  Store& s = store();
  const std::lock_guard<std::mutex> lock(s.mutex);
  const Mark first_kept = s.next - s.messages.size();
  const Mark from = std::max(m, first_kept);
  return {s.messages.begin() + static_cast<std::ptrdiff_t>(from - first_kept), s.messages.end()};
}

std::string security_messages_since(Mark m) {
  std::vector<std::string> v = since(m);
  v.erase(std::remove_if(v.begin(), v.end(), [](const std::string& x) { return !about_security(x); }), v.end());
  return joined(v);
}

std::string messages_since(Mark m) { return joined(since(m)); }

}  // namespace aero::transport::dds_log
