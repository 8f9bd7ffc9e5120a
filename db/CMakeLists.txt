# The mission archive: SQLite MissionStore, archive reader, replay, export.
find_package(SQLite3 REQUIRED)
find_package(OpenSSL REQUIRED)
nadir_module(nadir_db db nadir_mission SQLite::SQLite3 OpenSSL::Crypto Threads::Threads)
