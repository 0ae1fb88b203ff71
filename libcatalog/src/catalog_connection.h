#pragma once

// The SQLite connection under a Catalog, for libcatalog's stores, which keep their tables in the
// same file, and for the white-box tests of the catalog (tests/catalog). Nothing outside the
// library sees SQLite.

#include "rose/catalog/catalog.h"

namespace SQLite {
class Database;
}

namespace rose::catalog {

SQLite::Database& catalog_connection(Catalog& catalog);

}  // namespace rose::catalog
