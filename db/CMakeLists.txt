# The mission archive: storage only — the SQLite MissionStore, the reader,
# the schema, and the loader that turns a mission's rows into typed events.
find_package(SQLite3 REQUIRED)
find_package(OpenSSL REQUIRED)
nadir_module(nadir_db db nadir_mission SQLite::SQLite3 OpenSSL::Crypto Threads::Threads)
