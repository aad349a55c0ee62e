// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A minimal test harness: each test executable registers cases with MSC_TEST_CASE and
// runs them from main(). Cases whose name starts with "data/" need ../shared/data (or
// $MESH_SEQUENCE_DATA_DIR) and run only with --data; when that folder is absent they are
// skipped with a visible message and the executable exits with 77 (CTest's SKIP_RETURN_CODE).
//
//   test_x            run every case not under data/
//   test_x --data     run the data/ cases
//   test_x NAME...    run the cases whose name starts with one of NAME...

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_TEST_SUPPORT_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_TEST_SUPPORT_H

#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace msc_test {

struct Failure : std::exception {};
struct Skip { std::string why; };

struct Case { std::string name; std::function<void()> body; };
inline std::vector<Case>& registry() { static std::vector<Case> r; return r; }
inline int& failed_checks() { static int n = 0; return n; }

struct Registrar {
  Registrar(const char* name, std::function<void()> body) { registry().push_back({name, std::move(body)}); }
};

inline void report(const char* file, int line, const std::string& what)
{
  std::cerr << file << ":" << line << ": check failed: " << what << std::endl;
  ++failed_checks();
}

/// The folder of the shared real data, or an empty path when it is absent.
inline std::filesystem::path data_dir()
{
  const char* env = std::getenv("MESH_SEQUENCE_DATA_DIR");
#ifdef MSC_DATA_DIR
  std::filesystem::path p = env ? env : MSC_DATA_DIR;
#else
  std::filesystem::path p = env ? env : "../shared/data";
#endif
  return std::filesystem::is_directory(p) ? p : std::filesystem::path();
}

/// The folder of the shared data or a Skip when it is absent.
inline std::filesystem::path require_data_dir()
{
  std::filesystem::path p = data_dir();
  if(p.empty())
    throw Skip{"shared data folder not found (set MESH_SEQUENCE_DATA_DIR)"};
  return p;
}

/// A fresh temporary folder for a test's files.
inline std::filesystem::path temp_dir(const std::string& tag)
{
  std::filesystem::path p = std::filesystem::temp_directory_path()
    / ("msc_test_" + tag + "_" + std::to_string(std::rand()) + std::to_string(reinterpret_cast<std::uintptr_t>(&tag)));
  std::filesystem::create_directories(p);
  return p;
}

inline int run(int argc, char** argv)
{
  bool data = false;
  std::vector<std::string> prefixes;
  for(int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if(a == "--data") data = true; else prefixes.push_back(a);
  }
  // MSC_SKIP_CASES: name prefixes separated by '|', cases left out (reported as skipped);
  // run_sanitized_tests.sh leaves out the numerical properties the plain run has checked.
  std::vector<std::string> left_out;
  if(const char* env = std::getenv("MSC_SKIP_CASES")) {
    std::string list = env, item;
    for(char ch : list + "|") {
      if(ch != '|') { item += ch; continue; }
      if(!item.empty()) left_out.push_back(item);
      item.clear();
    }
  }
  int passed = 0, failed = 0, skipped = 0;
  for(const Case& c : registry()) {
    const bool is_data = c.name.rfind("data/", 0) == 0;
    bool selected = prefixes.empty() ? (is_data == data) : false;
    for(const std::string& p : prefixes) selected = selected || c.name.rfind(p, 0) == 0;
    if(!selected) continue;
    bool skip = false;
    for(const std::string& p : left_out) skip = skip || c.name.rfind(p, 0) == 0;
    if(skip) {
      ++skipped;
      std::cout << "SKIPPED " << c.name << ": left out by MSC_SKIP_CASES" << std::endl;
      continue;
    }
    const int before = failed_checks();
    try {
      c.body();
      if(failed_checks() == before) { ++passed; std::cout << "PASS " << c.name << std::endl; }
      else { ++failed; std::cout << "FAIL " << c.name << std::endl; }
    } catch(const Skip& s) {
      ++skipped; std::cout << "SKIPPED " << c.name << ": " << s.why << std::endl;
    } catch(const Failure&) {
      ++failed; std::cout << "FAIL " << c.name << " (aborted)" << std::endl;
    } catch(const std::exception& e) {
      ++failed; std::cout << "FAIL " << c.name << ": unexpected exception: " << e.what() << std::endl;
    }
  }
  std::cout << passed << " passed, " << failed << " failed, " << skipped << " skipped" << std::endl;
  if(failed > 0) return 1;
  if(passed == 0 && skipped > 0) return 77;
  return passed > 0 ? 0 : 1;
}

} // namespace msc_test

#define MSC_CONCAT2(a, b) a##b
#define MSC_CONCAT(a, b) MSC_CONCAT2(a, b)
#define MSC_TEST_CASE(NAME)                                                                  \
  static void MSC_CONCAT(msc_case_, __LINE__)();                                             \
  static msc_test::Registrar MSC_CONCAT(msc_reg_, __LINE__)(NAME, &MSC_CONCAT(msc_case_, __LINE__)); \
  static void MSC_CONCAT(msc_case_, __LINE__)()

#define MSC_CHECK(cond) \
  do { if(!(cond)) msc_test::report(__FILE__, __LINE__, #cond); } while(0)
#define MSC_REQUIRE(cond) \
  do { if(!(cond)) { msc_test::report(__FILE__, __LINE__, #cond); throw msc_test::Failure(); } } while(0)
#define MSC_CHECK_CLOSE(a, b, tol)                                                           \
  do { const double msc_a = (a), msc_b = (b);                                                \
       if(!(std::abs(msc_a - msc_b) <= (tol))) {                                             \
         std::ostringstream msc_os; msc_os << #a << " = " << msc_a << " vs " << #b << " = "  \
           << msc_b << " (tolerance " << (tol) << ")";                                       \
         msc_test::report(__FILE__, __LINE__, msc_os.str()); } } while(0)
/// Checks that STATEMENT throws EXCEPTION whose what() contains SUBSTRING.
#define MSC_CHECK_THROWS(STATEMENT, EXCEPTION, SUBSTRING)                                    \
  do { bool msc_thrown = false;                                                              \
       try { STATEMENT; } catch(const EXCEPTION& msc_e) {                                    \
         msc_thrown = true;                                                                  \
         if(std::string(msc_e.what()).find(SUBSTRING) == std::string::npos)                  \
           msc_test::report(__FILE__, __LINE__, std::string("message '") + msc_e.what()      \
                            + "' lacks '" + (SUBSTRING) + "'"); }                            \
       if(!msc_thrown) msc_test::report(__FILE__, __LINE__, #STATEMENT " did not throw " #EXCEPTION); \
  } while(0)

#define MSC_TEST_MAIN() int main(int argc, char** argv) { return msc_test::run(argc, argv); }

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_TEST_SUPPORT_H
