// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// All-or-nothing file output: a writer fills a temporary file created in the destination
// folder, and only a complete file is renamed over the target. A writer that throws, a
// full disk or a stream error leave the previous target untouched and no temporary behind.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SUPPORT_ATOMIC_FILE_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SUPPORT_ATOMIC_FILE_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <locale>
#include <ostream>
#include <random>
#include <string>
#include <system_error>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

// Creates a new, empty file of a unique name in `folder` and returns its path. The name
// starts with a dot (hidden, and skipped by folder readers) and the target's name, so a
// temporary left by a killed process is recognisable.
inline std::filesystem::path create_unique_temporary_file(const std::filesystem::path& folder,
                                                          const std::string& stem)
{
  static thread_local std::mt19937_64 rng{std::random_device{}()};
  for(int attempt = 0; attempt < 100; ++attempt) {
    const std::filesystem::path p =
      folder / ("." + stem + ".tmp" + std::to_string(rng() % 1000000000000ull));
    // "x": fail if the file exists (C11 / C++17 fopen), so two writers never share a temporary.
    if(std::FILE* f = std::fopen(p.string().c_str(), "wbx")) {
      std::fclose(f);
      return p;
    }
    std::error_code ec;
    if(!std::filesystem::exists(p, ec))
      break; // creation failed for another reason than a name clash: no write access, no folder
  }
  const std::string where = folder.empty() ? std::string(".") : folder.string();
  throw IO_error(where + ": cannot create a temporary file in this folder (missing folder or no write access)");
}

// Writes the file `target` through `writer`, atomically: `writer` receives a stream on a
// temporary file in the folder of `target` (binary mode, classic "C" locale); once it
// returns and the data are flushed without error, the temporary is renamed over `target`
// (an atomic replacement on POSIX file systems). If `writer` throws, the stream fails or the
// rename fails, the temporary is removed, `target` is left as it was, and the exception is
// propagated (stream and file-system failures as `IO_error` naming `target`).
// The replaced file's permissions are not carried over, and the data are not fsync'ed:
// this guards against partial files, not against power loss.
inline void write_file_atomically(const std::string& target,
                                  const std::function<void(std::ostream&)>& writer)
{
  const std::filesystem::path target_path(target);
  if(target_path.filename().empty())
    throw IO_error(target + ": not a file name");
  std::error_code ec;
  if(std::filesystem::is_directory(target_path, ec))
    throw IO_error(target + ": is a folder, cannot write a file there");

  const std::filesystem::path temp =
    create_unique_temporary_file(target_path.parent_path(), target_path.filename().string());
  try {
    {
      std::ofstream os(temp, std::ios::binary | std::ios::trunc);
      if(!os)
        throw IO_error(target + ": cannot open the temporary file " + temp.string() + " for writing");
      os.imbue(std::locale::classic());
      writer(os);
      os.flush();
      if(!os)
        throw IO_error(target + ": write error (disk full or stream failure)");
      os.close();
      if(os.fail())
        throw IO_error(target + ": write error when closing the file");
    }
    std::filesystem::rename(temp, target_path, ec);
    if(ec)
      throw IO_error(target + ": cannot replace the file (" + ec.message() + ")");
  } catch(...) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw;
  }
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SUPPORT_ATOMIC_FILE_H
