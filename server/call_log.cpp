#include "call_log.hpp"

#include <google/protobuf/util/json_util.h>
#include <google/protobuf/util/time_util.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include "m3plan/v1/call_log.pb.h"

namespace m3plan::server {
namespace {

std::string toJson(const v1::CallLogRecord& record) {
  std::string out;
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  (void)google::protobuf::util::MessageToJsonString(record, &out, options);
  return out;
}

std::string now() {
  return google::protobuf::util::TimeUtil::ToString(google::protobuf::util::TimeUtil::GetCurrentTime());
}

}  // namespace

CallLog::CallLog(const std::string& format, const std::string& level) : json_(format == "json") {
  logger_ = std::make_shared<spdlog::logger>("m3plan", std::make_shared<spdlog::sinks::stderr_sink_mt>());
  logger_->set_level(spdlog::level::from_str(level));
  // JSON lines carry their own time and level; text lines get spdlog's.
  logger_->set_pattern(json_ ? "%v" : "%Y-%m-%dT%H:%M:%S.%e %l %v");
  logger_->flush_on(spdlog::level::trace);
}

void CallLog::call(const CallRecord& r) const {
  const bool failed = r.code != "OK";
  if (json_) {
    v1::CallLogRecord record;
    record.set_time(now());
    record.set_level(failed ? "warn" : "info");
    record.set_rpc(r.rpc);
    record.set_request_id(r.requestId);
    record.set_peer(r.peer);
    record.set_code(r.code);
    record.set_plan_status(r.planStatus);
    record.set_duration_ms(r.durationMs);
    record.set_message(r.message);
    logger_->log(failed ? spdlog::level::warn : spdlog::level::info, toJson(record));
    return;
  }
  logger_->log(failed ? spdlog::level::warn : spdlog::level::info,
               "rpc={} request_id={} peer={} code={}{}{} duration_ms={:.1f}{}{}", r.rpc,
               r.requestId.empty() ? "-" : r.requestId, r.peer, r.code, r.planStatus.empty() ? "" : " plan_status=",
               r.planStatus, r.durationMs, r.message.empty() ? "" : " message=", r.message);
}

void CallLog::event(const std::string& level, const std::string& message) const {
  const auto l = spdlog::level::from_str(level);
  if (json_) {
    v1::CallLogRecord record;
    record.set_time(now());
    record.set_level(level);
    record.set_message(message);
    logger_->log(l, toJson(record));
    return;
  }
  logger_->log(l, "{}", message);
}

void CallLog::info(const std::string& message) const { event("info", message); }
void CallLog::warn(const std::string& message) const { event("warn", message); }
void CallLog::error(const std::string& message) const { event("error", message); }

}  // namespace m3plan::server
