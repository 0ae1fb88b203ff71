#pragma once

// What a catalog operation throws when the database refuses it. Every method of libcatalog turns
// SQLite's own exceptions into these, each naming the catalog file, so that a caller handles a
// catalog like any other file and no SQLite type leaves the library.

#include "rose/core/error.h"

namespace rose::catalog {

// Any failure of the database under a catalog operation (a full disk, an I/O error, a read-only
// file, a constraint): nothing of the failed statement was written.
class CatalogError : public core::FileError {
 public:
  using core::FileError::FileError;
};

// Another writer held the catalog past the busy timeout (ROSE_CATALOG_BUSY_TIMEOUT_MS): nothing of
// the write was written, and the same write may succeed later.
class CatalogBusyError : public CatalogError {
 public:
  using CatalogError::CatalogError;
};

// A conflict within this process's own connection (a table still read by a statement in use
// while it is dropped or changed): waiting does not resolve it, unlike CatalogBusyError.
class CatalogLockedError : public CatalogError {
 public:
  using CatalogError::CatalogError;
};

// The file is damaged (SQLite finds a malformed page, or the file is not a database at all).
class CatalogCorruptError : public CatalogError {
 public:
  using CatalogError::CatalogError;
};

}  // namespace rose::catalog
