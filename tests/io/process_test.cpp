#include "fuzzyforce/io/process.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace fs = std::filesystem;

namespace fuzzyforce {
namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("ff_process_" + name + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(ShellQuote, QuotesEveryWordInSingleQuotes) {
  EXPECT_EQ(shell_quote(""), "''");
  EXPECT_EQ(shell_quote("plain"), "'plain'");
  EXPECT_EQ(shell_quote("two words"), "'two words'");
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
  EXPECT_EQ(shell_quote("''"), "''\\'''\\'''");
  EXPECT_EQ(shell_quote("a\nb"), "'a\nb'");
}

TEST(ShellQuote, RoundTripsThroughBash) {
  const fs::path root = temp_dir("quote");
  for (const std::string s :
       {std::string("plain"), std::string("o d's \"q\" 50% $HOME `x` *"), std::string("it's"),
        std::string("a\\b \"c\" $(echo no) !x"), std::string("new\nline"),
        std::string("tab\there"), std::string(" lead and trail "), std::string("")}) {
    std::ofstream((root / "q.sh").string()) << "printf %s " << shell_quote(s) << " > "
                                            << shell_quote((root / "out").string());
    ASSERT_EQ(std::system(("bash " + shell_quote((root / "q.sh").string())).c_str()), 0) << s;
    EXPECT_EQ(read(root / "out"), s);
  }
  fs::remove_all(root);
}

TEST(Gnuplot, TerminalLinesPrintLabelsLiterally) {
  EXPECT_EQ(gnuplot_terminal("pngcairo", "size 900,600"),
            "set terminal pngcairo noenhanced size 900,600\n");
  EXPECT_EQ(gnuplot_terminal("svg"), "set terminal svg noenhanced\n");
}

TEST(Gnuplot, RunsAScriptInItsFolderAndNamesTheLogWhenItFails) {
  if (!gnuplot_installed()) GTEST_SKIP() << "gnuplot not on PATH";
  EXPECT_NO_THROW(require_gnuplot("--no-plot"));
  const fs::path root = temp_dir("gnuplot it's");
  const std::string dir = root.string();
  const GnuplotRun ok = run_gnuplot(
      dir, "ok.gp",
      gnuplot_terminal("pngcairo", "size 200,100") + "set output 'a_b.png'\n"
          "set title 'fuzzy_unidirectional'\nplot x t 'f_dm'\n",
      "ok.log");
  EXPECT_TRUE(ok.ok) << read(root / "ok.log");
  EXPECT_TRUE(ok.message.empty());
  EXPECT_GT(fs::file_size(root / "a_b.png"), 0u);
  EXPECT_NE(read(root / "ok.gp").find("noenhanced"), std::string::npos);

  const GnuplotRun bad = run_gnuplot(dir, "bad.gp", "this is no gnuplot command\n", "bad.log");
  EXPECT_FALSE(bad.ok);
  EXPECT_EQ(bad.message, dir + "/bad.gp: gnuplot failed; see " + dir + "/bad.log");
  EXPECT_FALSE(read(root / "bad.log").empty());
  fs::remove_all(root);
}

TEST(Gnuplot, MissingGnuplotNamesThePackageAndTheSkipOption) {
  const char* path = std::getenv("PATH");
  const std::string saved = path ? path : "";
  ::setenv("PATH", "/nonexistent", 1);
  EXPECT_FALSE(gnuplot_installed());
  try {
    require_gnuplot("--no-figures");
    ADD_FAILURE() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "gnuplot: not found on PATH; install the Debian package gnuplot-nox "
                 "(apt-get install gnuplot-nox) or pass --no-figures");
  }
  try {
    require_gnuplot();
    ADD_FAILURE() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "gnuplot: not found on PATH; install the Debian package gnuplot-nox "
                 "(apt-get install gnuplot-nox)");
  }
  ::setenv("PATH", saved.c_str(), 1);
}

}  // namespace
}  // namespace fuzzyforce
