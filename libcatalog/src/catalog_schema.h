#pragma once

namespace SQLite {
class Database;
}

namespace rose::catalog {

// Brings the database to the newest schema version, one numbered step at a time, each in its own
// transaction with its `PRAGMA user_version` bump, so that an interrupted migration resumes and a
// migrated file is left untouched. Returns the version after migration. Throws FileError if the
// file's version is newer than this build knows.
int migrate_catalog(SQLite::Database& database, int newest_version);

}  // namespace rose::catalog
