#pragma once
// `flutterlab db export` as a whole (docs/database.md, "Export"): one folder holding a CSV per
// entity, a frame CSV per airfoil frame and a JSON document per specimen, written atomically.
#include "db/Connection.h"

#include <optional>
#include <string>
#include <vector>

namespace flutter::db {

// The file-name part that stands for a record's name (specimen code, frame name): every byte
// outside [A-Za-z0-9-] is percent-encoded as %XX (upper-case hex), so that distinct names give
// distinct, portable file names ("A_B" → "A%5FB", "A B" → "A%20B", "A:B" → "A%3AB", "翼" →
// "%E7%BF%BC") and decodeExportName() gives the name back. An encoding longer than
// kMaxExportNameBytes is cut on a %XX boundary and ends in '~' and 16 hex digits of a 64-bit
// FNV-1a hash of the whole name: still unique (an export refuses a clash) but not reversible
// from the file name alone (a specimen's document names its code inside).
inline constexpr std::size_t kMaxExportNameBytes = 200;
std::string exportName(const std::string& name);
// The name an exportName() stands for; nullopt when `stem` is not such an encoding (a hashed
// long name, a character outside [A-Za-z0-9-%] or a malformed %XX).
std::optional<std::string> decodeExportName(const std::string& stem);

// Writes the export into the folder `outDir`: into a temporary folder beside it
// (".<name>.partial-<pid>"), renamed to `outDir` once every file is complete, so that a failure
// leaves neither `outDir` nor the temporary folder. `outDir` must not exist or be an empty
// folder (InputError otherwise: an export is never merged into other files); missing parent
// folders are created. With `specimen`, only that specimen's document. Returns the paths
// written, under `outDir`.
std::vector<std::string> exportFolder(Connection& c, const std::string& outDir,
                                      const std::optional<std::string>& specimen = std::nullopt);

}  // namespace flutter::db
