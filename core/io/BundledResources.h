#pragma once
#include <string>

// The reference CSV files of resources/, compiled in (see cmake/EmbedResources.cmake).
// Their provenance columns travel with them; resources/README.md names the sources.
namespace flutter::bundled {
const std::string& materialsCsv();
const std::string& specimensCsv();
}  // namespace flutter::bundled
