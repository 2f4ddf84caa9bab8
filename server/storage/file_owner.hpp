#pragma once
// Keeping a database usable by the service user when a command ran as root.
// `clicker admin add-user` (or export, backup) run with sudo creates the
// file, or its -wal and -shm, or its folder, owned by root; the service,
// running as its own user, then cannot write them and every participant's
// answer fails to save.

#include <filesystem>

namespace clicker::storage {

// When this process runs as root: finds the nearest folder above the
// database not owned by root (e.g. /var/lib/clicker, owned by the service
// user) and gives its owner and group every root-owned folder between it and
// the database and every root-owned file of the database (the file, its
// -wal, -shm, -journal and .lock). Otherwise, or when every folder up to /
// is root's, nothing. Never throws; returns how many paths changed owner.
int give_to_folder_owner(const std::filesystem::path& db_file);

} // namespace clicker::storage
