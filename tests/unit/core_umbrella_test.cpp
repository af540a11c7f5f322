// The umbrella header fetrans/fetrans.hpp includes every public header (all but the
// templates' *_impl.hpp, which their headers include), and it compiles on its own.
#include "fetrans/fetrans.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

TEST(Umbrella, IncludesEveryPublicHeader) {
  const fs::path include_dir = fs::path(FETRANS_SOURCE_DIR) / "include";
  std::ifstream in(include_dir / "fetrans" / "fetrans.hpp");
  ASSERT_TRUE(in) << "cannot read the umbrella header under " << include_dir;
  std::stringstream text;
  text << in.rdbuf();
  int headers = 0;
  for (const auto& entry : fs::recursive_directory_iterator(include_dir / "fetrans")) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".hpp" || name == "fetrans.hpp" ||
        (name.size() > 9 && name.compare(name.size() - 9, 9, "_impl.hpp") == 0))
      continue;
    const std::string line =
        "#include \"" + fs::relative(entry.path(), include_dir).generic_string() + "\"";
    EXPECT_NE(text.str().find(line), std::string::npos) << "fetrans.hpp lacks " << line;
    ++headers;
  }
  EXPECT_GT(headers, 40);  // the tree was found and walked
}
