#pragma once
// For DDS tests: a process spec (YAML text) hosted on a thread of the test, stopped and joined when the
// object goes out of scope, also when a failed ASSERT returns early (a joinable thread would terminate).
#include <atomic>
#include <string>
#include <thread>

#include "mavstack/builtin/builtin.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/runtime/process.hpp"

namespace mavstack::test {
class HostedProcess {
 public:
  explicit HostedProcess(const std::string& yaml)
      : spec_(runtime::load_process_spec(config::ConfigNode::load_string(yaml, "test_process.yaml"),
                                         runtime::builtin_registry())),
        thread_([this] { result_ = runtime::run_process(spec_, stop_); }) {}
  ~HostedProcess() { stop(); }
  HostedProcess(const HostedProcess&) = delete;
  HostedProcess& operator=(const HostedProcess&) = delete;

  /// Stops the process and waits for it; the result is then complete.
  const runtime::ProcessResult& stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    return result_;
  }

 private:
  runtime::ProcessSpec spec_;
  std::atomic<bool> stop_{false};
  runtime::ProcessResult result_;
  std::thread thread_;
};
}  // namespace mavstack::test
