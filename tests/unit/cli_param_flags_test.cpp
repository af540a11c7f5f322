#include "param_flags.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "test_support.hpp"

namespace fetrans::cli {
namespace {

struct FlagParams {
  int batch_size;
  double learning_rate;
  bool shuffle;
  std::string normalise;
  FETRANS_PARAMS(FlagParams)
  template <class V>
  void visit(V&& v) {
    v(param("batch_size", batch_size, 100).min(1).help("frames per minibatch"));
    v(param("learning_rate", learning_rate, 1e-3).above(0.0).help("step size"));
    v(param("shuffle", shuffle, true).help("shuffle each epoch"));
    v(param("normalise", normalise, "per_dim")
          .choices({{"per_dim", "per_dim"}, {"global", "global"}})
          .help("normalisation"));
  }
};

// Parses `args` (without the program name) into a fresh FlagParams.
struct Parsed {
  FlagParams params;
  ParamFlags flags;
  CLI::App app{"test"};
  void parse(std::vector<std::string> args) {
    flags.add(&app, params, "Training");
    flags.add_config_option(&app);
    std::reverse(args.begin(), args.end());  // CLI11 takes the arguments in reverse
    app.parse(args);
    flags.apply();
  }
};

std::string write_file(const std::string& name, const std::string& text) {
  static const auto dir = testing::fresh_temp_dir("param-flags");
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(ParamFlags, FlagsSetParametersWithDashedNames) {
  Parsed p;
  p.parse({"--batch-size", "64", "--learning-rate=2e-4", "--no-shuffle", "--normalise", "global"});
  EXPECT_EQ(p.params.batch_size, 64);
  EXPECT_DOUBLE_EQ(p.params.learning_rate, 2e-4);
  EXPECT_FALSE(p.params.shuffle);
  EXPECT_EQ(p.params.normalise, "global");
}

TEST(ParamFlags, HelpShowsDescriptionDefaultAndRange) {
  Parsed p;
  FlagParams params;
  p.flags.add(&p.app, params, "Training");
  const std::string help = p.app.help();
  EXPECT_NE(help.find("--batch-size INT"), std::string::npos) << help;
  EXPECT_NE(help.find("frames per minibatch [default: 100; >= 1]"), std::string::npos) << help;
  EXPECT_NE(help.find("--no-shuffle"), std::string::npos) << help;
  EXPECT_NE(help.find("[default: per_dim; one of: per_dim, global]"), std::string::npos) << help;
  EXPECT_NE(help.find("Training"), std::string::npos) << help;
}

TEST(ParamFlags, FlagsOverrideTheConfigFileWhateverTheOrder) {
  const auto config = write_file("config.json", R"({"batch_size": 10, "shuffle": false,
                                                    "learning_rate": 0.5})");
  Parsed p;
  p.parse({"--batch-size", "20", "--config", config});
  EXPECT_EQ(p.params.batch_size, 20);            // the flag wins
  EXPECT_FALSE(p.params.shuffle);                // from the file
  EXPECT_DOUBLE_EQ(p.params.learning_rate, 0.5);  // from the file
  EXPECT_EQ(p.flags.effective().dump(),
            R"({"batch_size":20,"learning_rate":0.5,"shuffle":false,"normalise":"per_dim"})");
}

TEST(ParamFlags, BadValuesNameTheFlagOrTheFileAndKey) {
  {
    Parsed p;
    try {
      p.parse({"--batch-size", "0"});
      FAIL() << "no exception";
    } catch (const InvalidArgument& e) {
      EXPECT_STREQ(e.what(), "--batch-size: FlagParams: batch_size (0) is below its minimum 1");
    }
  }
  {
    const auto config = write_file("unknown.json", R"({"epochs": 3})");
    Parsed p;
    try {
      p.parse({"--config", config});
      FAIL() << "no exception";
    } catch (const InvalidArgument& e) {
      EXPECT_EQ(std::string(e.what()), config + ": unknown parameter 'epochs' for this command");
    }
  }
  {
    const auto config = write_file("wrong-type.json", R"({"batch_size": "ten"})");
    Parsed p;
    try {
      p.parse({"--config", config});
      FAIL() << "no exception";
    } catch (const InvalidArgument& e) {
      EXPECT_EQ(std::string(e.what()),
                config + ": FlagParams: batch_size: expected an integer, got \"ten\"");
    }
  }
}

struct OtherParams {
  int batch_size;
  int epochs;
  FETRANS_PARAMS(OtherParams)
  template <class V>
  void visit(V&& v) {
    v(param("batch_size", batch_size, 50).min(1).help("the same name in another struct"));
    v(param("epochs", epochs, 3).min(1).help("epochs"));
  }
};

TEST(ParamFlags, ASharedNameIsOneFlagThatSetsEveryStruct) {
  FlagParams a;
  OtherParams b;
  ParamFlags flags;
  CLI::App app{"test"};
  flags.add(&app, a, "A");
  flags.add(&app, b, "B");
  std::vector<std::string> args{"7", "--batch-size"};
  app.parse(args);
  flags.apply();
  EXPECT_EQ(a.batch_size, 7);
  EXPECT_EQ(b.batch_size, 7);
  EXPECT_EQ(b.epochs, 3);
  const auto effective = flags.effective();
  EXPECT_EQ(effective.size(), 5u);  // batch_size once
}

TEST(ParamFlags, MalformedOrMissingConfigFiles) {
  const auto config = write_file("broken.json", "{\n  \"batch_size\": 10,\n  oops\n}");
  try {
    read_json_file(config);
    FAIL() << "no exception";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line().value(), 3);
    EXPECT_EQ(e.file(), config);
  }
  EXPECT_THROW(read_json_file("/no/such/config.json"), IoError);
}

}  // namespace
}  // namespace fetrans::cli
