#include "sqlite_error.h"

#include <sqlite3.h>

#include "rose/catalog/catalog_error.h"

namespace rose::catalog {

void throw_catalog_error(const std::filesystem::path& catalog, const SQLite::Exception& error,
                         const std::string& doing) {
  const std::string message = (doing.empty() ? "" : doing + ": ") + error.what();
  // SQLiteCpp's own errors (a column asked for that a row lacks) carry no SQLite code (-1).
  switch (error.getErrorCode() & 0xff) {
    case SQLITE_BUSY:
      throw CatalogBusyError(catalog, "busy, another writer holds it: " + message);
    case SQLITE_LOCKED:
      throw CatalogLockedError(catalog,
                               "locked by a statement of this process still in use: " + message);
    case SQLITE_NOTADB:
      throw CatalogCorruptError(catalog, message + " (not an SQLite database, or a damaged one)");
    case SQLITE_CORRUPT:
      throw CatalogCorruptError(catalog,
                                "the catalog is damaged (" + message +
                                    "); restore it from a copy, or index the datasets again "
                                    "into a new one");
    case SQLITE_FULL:
      throw CatalogError(catalog, "the disk is full: " + message);
    case SQLITE_READONLY:
      throw CatalogError(catalog, "the catalog cannot be written (" + message +
                                      "); check the file's and its folder's permissions");
    default:
      throw CatalogError(catalog, message);
  }
}

}  // namespace rose::catalog
