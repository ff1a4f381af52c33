#pragma once
// Source texts compiled into mavstack_idl (see idl/embed_text.cmake).
namespace mavstack::msg::embedded {
extern const char* const k_header_idl;
extern const char* const k_sensors_idl;
extern const char* const k_state_idl;
extern const char* const k_control_idl;
extern const char* const k_trajectory_idl;
extern const char* const k_status_idl;
extern const char* const k_topics_yaml;  // idl/topics.yaml
}  // namespace mavstack::msg::embedded
