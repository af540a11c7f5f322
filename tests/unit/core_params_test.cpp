#include "fetrans/core/params.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace fetrans {
namespace {

enum class Norm { PerDim, Global };

// A parameter struct in the shape every *Params struct of the library has.
struct ToyParams {
  int batch_size;
  double learning_rate;
  bool shuffle;
  Norm normalise;
  std::string label;
  FETRANS_PARAMS(ToyParams)
  template <class V>
  void visit(V&& v) {
    v(param("batch_size", batch_size, 100).min(1).max(100000).help("frames per minibatch"));
    v(param("learning_rate", learning_rate, 1e-3).above(0.0).help("step size of W"));
    v(param("shuffle", shuffle, true).help("shuffle the frames each epoch"));
    v(param("normalise", normalise, Norm::PerDim)
          .choices({{"per_dim", Norm::PerDim}, {"global", Norm::Global}})
          .help("z-score per dimension or one global scale"));
    v(param("label", label, "toy").help("a free text"));
  }
};

TEST(Params, ConstructorAppliesDeclaredDefaults) {
  const ToyParams p;
  EXPECT_EQ(p.batch_size, 100);
  EXPECT_DOUBLE_EQ(p.learning_rate, 1e-3);
  EXPECT_TRUE(p.shuffle);
  EXPECT_EQ(p.normalise, Norm::PerDim);
  EXPECT_EQ(p.label, "toy");
}

TEST(Params, EntriesDescribeEveryParameterInOrder) {
  ToyParams p;
  const auto entries = param_entries(p);
  ASSERT_EQ(entries.size(), 5u);
  EXPECT_EQ(entries[0].name, "batch_size");
  EXPECT_EQ(entries[0].kind, ParamKind::Integer);
  EXPECT_EQ(entries[0].default_text, "100");
  EXPECT_EQ(entries[0].range_text, "[1, 100000]");
  EXPECT_EQ(entries[0].description, "frames per minibatch");
  EXPECT_EQ(entries[1].kind, ParamKind::Real);
  EXPECT_EQ(entries[1].default_text, "0.001");
  EXPECT_EQ(entries[1].range_text, "> 0");
  EXPECT_EQ(entries[2].kind, ParamKind::Bool);
  EXPECT_EQ(entries[3].kind, ParamKind::Text);
  EXPECT_EQ(entries[3].range_text, "one of: per_dim, global");
  EXPECT_EQ(entries[3].choices, (std::vector<std::string>{"per_dim", "global"}));
  EXPECT_EQ(entries[4].range_text, "");
}

TEST(Params, SetFromTextParsesAndValidates) {
  ToyParams p;
  set_param(p, "batch_size", "64");
  set_param(p, "learning_rate", "2.5e-4");
  set_param(p, "shuffle", "no");
  set_param(p, "normalise", "global");
  EXPECT_EQ(p.batch_size, 64);
  EXPECT_DOUBLE_EQ(p.learning_rate, 2.5e-4);
  EXPECT_FALSE(p.shuffle);
  EXPECT_EQ(p.normalise, Norm::Global);
}

// The message must name the struct, the parameter and the offending value.
TEST(Params, OutOfRangeValuesAreRefusedWithNameAndValue) {
  ToyParams p;
  EXPECT_EQ(testing::error_of<InvalidArgument>([&] { set_param(p, "batch_size", "0"); }),
            "ToyParams: batch_size (0) is below its minimum 1");
  EXPECT_EQ(testing::error_of<InvalidArgument>([&] { set_param(p, "batch_size", "100001"); }),
            "ToyParams: batch_size (100001) is above its maximum 100000");
  EXPECT_EQ(testing::error_of<InvalidArgument>([&] { set_param(p, "learning_rate", "0"); }),
            "ToyParams: learning_rate (0) must be greater than 0");
  EXPECT_EQ(testing::error_of<InvalidArgument>([&] { set_param(p, "learning_rate", "nan"); }),
            "ToyParams: learning_rate (nan) must be a finite number");
  EXPECT_EQ(testing::error_of<InvalidArgument>([&] { set_param(p, "normalise", "median"); }),
            "ToyParams: normalise (median) must be one of: per_dim, global");
  EXPECT_EQ(testing::error_of<InvalidArgument>([&] { set_param(p, "batch_size", "12x"); }),
            "ToyParams: batch_size: cannot read '12x' as an integer");
  EXPECT_EQ(testing::error_of<InvalidArgument>([&] { set_param(p, "shuffle", "maybe"); }),
            "ToyParams: shuffle: cannot read 'maybe' as a boolean (true/false)");
  EXPECT_EQ(testing::error_of<InvalidArgument>([&] { set_param(p, "batch", "1"); }),
            "ToyParams: unknown parameter 'batch' (known: batch_size, learning_rate, shuffle, "
            "normalise, label)");
  // A refused value leaves the field as it was.
  EXPECT_EQ(p.batch_size, 100);
}

TEST(Params, ValidateChecksFieldsSetDirectly) {
  ToyParams p;
  EXPECT_NO_THROW(validate(p));
  p.batch_size = -3;
  EXPECT_EQ(testing::error_of<InvalidArgument>([&] { validate(p); }), "ToyParams: batch_size (-3) is below its minimum 1");
}

TEST(Params, JsonRoundTripAndErrors) {
  ToyParams p;
  p.batch_size = 7;
  p.normalise = Norm::Global;
  p.label = "quote \" inside";
  const auto j = params_to_json(p);
  EXPECT_EQ(j.dump(),
            R"({"batch_size":7,"learning_rate":0.001,"shuffle":true,"normalise":"global",)"
            R"("label":"quote \" inside"})");
  ToyParams q;
  params_from_json(q, j);
  EXPECT_EQ(params_to_json(q), j);

  ToyParams r;
  params_from_json(r, nlohmann::json::parse(R"({"shuffle": false})"));
  EXPECT_FALSE(r.shuffle);
  EXPECT_EQ(r.batch_size, 100);  // absent keys keep their value
  EXPECT_EQ(testing::error_of<InvalidArgument>([&] { params_from_json(r, nlohmann::json::parse(R"({"batch_size": 2.5})")); }),
            "ToyParams: batch_size: expected an integer, got 2.5");
  EXPECT_EQ(testing::error_of<InvalidArgument>([&] { params_from_json(r, nlohmann::json::parse(R"({"batch_size": 0})")); }),
            "ToyParams: batch_size (0) is below its minimum 1");
  EXPECT_EQ(testing::error_of<InvalidArgument>([&] { params_from_json(r, nlohmann::json::parse(R"({"epochs": 3})")); }),
            "ToyParams: unknown parameter 'epochs' (known: batch_size, learning_rate, shuffle, "
            "normalise, label)");
  EXPECT_EQ(testing::error_of<InvalidArgument>([&] { params_from_json(r, nlohmann::json::parse("[1]")); }),
            "ToyParams: expected a JSON object, got [1]");
  EXPECT_EQ(testing::error_of<InvalidArgument>([&] { params_from_json(r, nlohmann::json::parse(R"({"batch_size": 1e12})")); }),
            "ToyParams: batch_size: expected an integer, got 1000000000000.0");
}

TEST(Params, IntegerOverflowIsRefused) {
  ToyParams p;
  EXPECT_EQ(testing::error_of<InvalidArgument>([&] { set_param(p, "batch_size", "99999999999"); }),
            "ToyParams: batch_size: cannot read '99999999999' as an integer");
}

TEST(Params, ReprListsEveryValue) {
  ToyParams p;
  EXPECT_EQ(params_repr(p),
            "ToyParams(batch_size=100, learning_rate=0.001, shuffle=true, normalise='per_dim', "
            "label='toy')");
}

TEST(Params, RealsFormatAsShortestRoundTrip) {
  EXPECT_EQ(detail::format_real(0.1), "0.1");
  EXPECT_EQ(detail::format_real(1e-6), "1e-06");
  EXPECT_EQ(detail::format_real(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(detail::format_real(150.0), "150");
  EXPECT_EQ(detail::format_real(-2.5e300), "-2.5e+300");
}

}  // namespace
}  // namespace fetrans
