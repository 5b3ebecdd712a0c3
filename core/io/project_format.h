#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/io/project.h"
#include "core/pipeline/mesh_options.h"

// The project file (.fmproj): one JSON object holding the domain, the meshing options and the
// mesh, if any. Written one item per line:
//
//   {
//     "format": "frontmesh-project", "version": 1,
//     "domain": {
//       "vertices": [{"x": 0, "y": 0, "size": 0.1, "marker": 1}, ...],
//       "segments": [{"a": 0, "b": 1, "marker": 1}, ...],
//       "holes": [[0.5, 0.5], ...],
//       "regions": [{"x": 0.5, "y": 0.5, "attribute": 2, "maxArea": -1}, ...]
//     },
//     "options": {the fields of MeshOptions: see meshOptionsToJson},
//     "mesh": {"points": [[x, y], ...], "triangles": [[a, b, c], ...], "tags": [t, ...],
//              "segments": [[a, b, marker], ...]}
//   }
//
// Reading is strict about what is there (types, indices, finite numbers, consistent mesh; a
// FormatError names the line and the JSON path) and lenient about what is not: any missing
// field that has a default takes the default of its struct, so files from older versions open,
// and fields it does not know are ignored. A file of a newer format version is refused. The
// domain of a file with a mesh and no domain is the mesh's boundary.
namespace fm {

inline constexpr int kProjectFormatVersion = 1;

Project readProject(const std::string& path);
// threads: formatting the mesh (0: all); the file is the same for any count.
void writeProject(const std::string& path, const Project& project, int threads = 1);

// A parsed JSON file that keeps its text, so that every problem names a line and a JSON pointer.
class JsonDocument {
 public:
  explicit JsonDocument(const std::string& path);  // reads and parses; FormatError if it cannot
  const nlohmann::json& root() const { return root_; }
  const std::string& path() const { return path_; }

  // pointer: an RFC 6901 JSON pointer such as "/domain/segments/3/a".
  [[noreturn]] void fail(const std::string& pointer, const std::string& problem) const;
  // The line where the value at pointer starts, or its nearest existing ancestor's.
  int lineOf(const std::string& pointer) const;

  // The member `key` of the object at `pointer`, or nullptr when it is missing. A FormatError
  // when `object` is not an object.
  const nlohmann::json* member(const nlohmann::json& object, const std::string& pointer,
                               const char* key) const;
  // Reads member `key` into value; a missing key leaves value as it is (the struct's default).
  // A value of the wrong type, a non-finite number or an integer out of range is a FormatError.
  void read(const nlohmann::json& object, const std::string& pointer, const char* key,
            double& value) const;
  void read(const nlohmann::json& object, const std::string& pointer, const char* key,
            int& value) const;
  void read(const nlohmann::json& object, const std::string& pointer, const char* key,
            bool& value) const;
  void read(const nlohmann::json& object, const std::string& pointer, const char* key,
            std::string& value) const;
  double number(const nlohmann::json& value, const std::string& pointer) const;
  int integer(const nlohmann::json& value, const std::string& pointer) const;

 private:
  std::string path_;
  std::string text_;
  nlohmann::json root_;
};

// The options part on its own. Whoever adds a field to MeshOptions (or to a struct inside it)
// adds it to both functions; reading a missing field keeps the struct's default.
nlohmann::ordered_json meshOptionsToJson(const MeshOptions& options);
MeshOptions meshOptionsFromJson(const nlohmann::json& json, const std::string& pointer,
                                const JsonDocument& document);

}  // namespace fm
