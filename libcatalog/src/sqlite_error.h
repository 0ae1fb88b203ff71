#pragma once

// How libcatalog reports a SQLite failure: as the toolkit's own error for it (catalog_error.h),
// naming the catalog. Every public method that touches the database ends in
//   } catch (const SQLite::Exception& error) {
//     throw_catalog_error(path, error);
//   }
// (a function-try-block), so that no SQLite exception leaves the library.

#include <SQLiteCpp/Exception.h>

#include <filesystem>
#include <string>

namespace rose::catalog {

// Throws CatalogBusyError, CatalogLockedError, CatalogCorruptError or CatalogError for `error`,
// naming `catalog`; `doing` ("cannot open as a catalog") goes before SQLite's message.
[[noreturn]] void throw_catalog_error(const std::filesystem::path& catalog,
                                      const SQLite::Exception& error,
                                      const std::string& doing = "");

}  // namespace rose::catalog
