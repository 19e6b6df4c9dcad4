#pragma once
/// \file
/// \brief The server's logs through spdlog: one line per call (request_id, RPC, code, plan status,
/// duration), as text or as JSON lines (a CallLogRecord in protobuf's JSON mapping).

#include <memory>
#include <string>

namespace spdlog {
class logger;
}

namespace m3plan::server {

/// \brief One finished call.
struct CallRecord {
  std::string rpc;
  std::string requestId;
  std::string peer;
  std::string code = "OK";  ///< gRPC status code name
  std::string planStatus;   ///< for plans that ran
  double durationMs = 0.0;
  std::string message;
};

/// \brief Writes the server's log lines to stderr.
class CallLog {
 public:
  /// \brief `format` "text" or "json"; `level` as spdlog names it (info, debug, …).
  CallLog(const std::string& format, const std::string& level);
  void call(const CallRecord& record) const;
  void info(const std::string& message) const;
  void warn(const std::string& message) const;
  void error(const std::string& message) const;

 private:
  void event(const std::string& level, const std::string& message) const;
  bool json_;
  std::shared_ptr<spdlog::logger> logger_;
};

}  // namespace m3plan::server
