#pragma once
// Where mavstack's data files and plugin libraries are, found at run time: an installed `mav` needs no
// source tree, and nothing here is a path compiled in.
#include <string>
#include <vector>

namespace mavstack::paths {
/// The folder of mavstack's data files, laid out as deploy/ in the source tree (qos/, vehicles/,
/// processes/, deployments/, scenarios/, ...). The first of:
///   1. $MAVSTACK_DATA_DIR, if set and not empty;
///   2. share/mavstack beside the library folder of this code (libmavstack_common.so): <prefix>/lib/..
///      in an installed tree, and in the build tree too, which has the same layout (build/lib/,
///      build/share/mavstack, a link to deploy/ made by CMake);
///   3. share/mavstack beside the folder of the running executable (<prefix>/bin/..).
/// Not cached: start-up only. @throws std::runtime_error if $MAVSTACK_DATA_DIR is not a folder, or,
/// without it, naming the folders tried if none exists.
std::string data_dir();

/// data_dir() + "/" + relative, e.g. data_file("qos/mavstack_profiles.xml"). Whether the file exists is
/// the caller's concern (its error names the path). @throws as data_dir().
std::string data_file(const std::string& relative);

/// The folders of $MAVSTACK_PLUGIN_PATH (':'-separated, empty entries skipped), in order.
std::vector<std::string> plugin_search_path();

/// The file a plugin library named in a config file refers to. An absolute path is taken as is; a bare
/// file name (no '/') is searched in plugin_search_path(), and taken relative to `base_dir` (the folder
/// of the config file) if it is in none of them; any other relative path is relative to `base_dir`.
/// Whether the result exists is for dlopen() to say.
std::string resolve_plugin(const std::string& name, const std::string& base_dir);
}  // namespace mavstack::paths
