#include "fetrans/synth/phonetics.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <sstream>
#include <string_view>

#include "fetrans/core/errors.hpp"
#include "streams.hpp"

namespace fetrans::synth {

namespace detail {
extern const std::string_view kLexiconText;
}

namespace {

using PC = PhoneClass;
using V = Viseme;

// Mean neutral durations after the segment duration tables of read English speech
// (stressed vowels are lengthened and unstressed ones shortened where durations are drawn).
const PhoneInfo kPhones[] = {
    {"AA", PC::Vowel, V::Open, 0.120},        {"AE", PC::Vowel, V::OpenFront, 0.120},
    {"AH", PC::Vowel, V::Mid, 0.075},         {"AO", PC::Vowel, V::OpenRounded, 0.115},
    {"AW", PC::Diphthong, V::DiphthongAW, 0.155}, {"AY", PC::Diphthong, V::DiphthongAY, 0.145},
    {"EH", PC::Vowel, V::MidFront, 0.085},    {"ER", PC::Vowel, V::Rhotacised, 0.100},
    {"EY", PC::Diphthong, V::DiphthongEY, 0.125}, {"IH", PC::Vowel, V::NearFront, 0.070},
    {"IY", PC::Vowel, V::CloseFront, 0.100},  {"OW", PC::Diphthong, V::DiphthongOW, 0.125},
    {"OY", PC::Diphthong, V::DiphthongOY, 0.160}, {"UH", PC::Vowel, V::NearRounded, 0.070},
    {"UW", PC::Vowel, V::CloseRounded, 0.100},
    {"B", PC::Stop, V::Bilabial, 0.065},      {"P", PC::Stop, V::Bilabial, 0.075},
    {"M", PC::Nasal, V::Bilabial, 0.070},     {"F", PC::Fricative, V::Labiodental, 0.090},
    {"V", PC::Fricative, V::Labiodental, 0.060}, {"TH", PC::Fricative, V::Dental, 0.085},
    {"DH", PC::Fricative, V::Dental, 0.045},  {"T", PC::Stop, V::Alveolar, 0.065},
    {"D", PC::Stop, V::Alveolar, 0.055},      {"N", PC::Nasal, V::Alveolar, 0.060},
    {"S", PC::Fricative, V::Sibilant, 0.100}, {"Z", PC::Fricative, V::Sibilant, 0.075},
    {"SH", PC::Fricative, V::Postalveolar, 0.105}, {"ZH", PC::Fricative, V::Postalveolar, 0.080},
    {"CH", PC::Affricate, V::Postalveolar, 0.100}, {"JH", PC::Affricate, V::Postalveolar, 0.085},
    {"K", PC::Stop, V::Velar, 0.075},         {"G", PC::Stop, V::Velar, 0.060},
    {"NG", PC::Nasal, V::Velar, 0.070},       {"HH", PC::Aspirate, V::Glottal, 0.060},
    {"R", PC::Liquid, V::Rhotic, 0.060},      {"L", PC::Liquid, V::Lateral, 0.060},
    {"W", PC::Glide, V::LabialGlide, 0.060},  {"Y", PC::Glide, V::PalatalGlide, 0.055},
};

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

const std::vector<Word>& parsed_lexicon() {
  static const std::vector<Word> words = [] {
    std::vector<Word> out;
    std::istringstream in{std::string(detail::kLexiconText)};
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string text, phone;
      if (!(fields >> text)) continue;
      Word w;
      w.function_word = text[0] == '*';
      w.text = w.function_word ? text.substr(1) : text;
      while (fields >> phone) {
        phone_info(phone);  // every phone must be known
        w.phones.push_back(phone);
      }
      out.push_back(std::move(w));
    }
    std::sort(out.begin(), out.end(), [](const Word& a, const Word& b) { return a.text < b.text; });
    return out;
  }();
  return words;
}

}  // namespace

std::string phone_base(const std::string& phone) {
  std::string base = upper(phone);
  while (!base.empty() && std::isdigit(static_cast<unsigned char>(base.back()))) base.pop_back();
  return base;
}

int phone_stress(const std::string& phone) {
  if (phone.empty() || !std::isdigit(static_cast<unsigned char>(phone.back()))) return -1;
  return phone.back() - '0';
}

const PhoneInfo& phone_info(const std::string& phone) {
  const std::string base = phone_base(phone);
  for (const PhoneInfo& p : kPhones)
    if (base == p.symbol) return p;
  throw InvalidArgument("synth: '" + phone + "' is not an ARPAbet phone");
}

const std::vector<std::string>& arpabet_phones() {
  static const std::vector<std::string> phones = [] {
    std::vector<std::string> out;
    for (const PhoneInfo& p : kPhones) out.emplace_back(p.symbol);
    return out;
  }();
  return phones;
}

const std::vector<Word>& lexicon() { return parsed_lexicon(); }

const Word& lookup_word(const std::string& word) {
  const std::string key = upper(word);
  const auto& words = parsed_lexicon();
  auto it = std::lower_bound(words.begin(), words.end(), key,
                             [](const Word& w, const std::string& k) { return w.text < k; });
  if (it == words.end() || it->text != key)
    throw InvalidArgument("synth: the word '" + word + "' is not in the built-in lexicon (" +
                          std::to_string(words.size()) + " words)");
  return *it;
}

Sentence sentence_from_text(int id, const std::string& text) {
  Sentence s;
  s.id = id;
  s.text = text;
  std::string token;
  auto flush = [&] {
    if (token.empty()) return;
    Word w = lookup_word(token);
    w.text = lower(token);
    s.words.push_back(std::move(w));
    token.clear();
  };
  for (char c : text) {
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '\'') token += c;
    else flush();
  }
  flush();
  if (s.words.empty()) throw InvalidArgument("synth: sentence " + std::to_string(id) + " has no words");
  return s;
}

std::vector<Sentence> make_sentences(std::uint64_t seed, int count) {
  if (count < 0) throw InvalidArgument("synth: sentence count (" + std::to_string(count) + ") is negative");
  const auto& words = parsed_lexicon();
  std::vector<Index> content, function;
  for (std::size_t i = 0; i < words.size(); ++i)
    (words[i].function_word ? function : content).push_back(static_cast<Index>(i));
  std::map<std::string, double> used;  // phone -> occurrences so far
  for (const auto& p : arpabet_phones()) used[p] = 0.0;
  std::vector<Sentence> out;
  out.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    auto rng = detail::stream(seed, detail::Purpose::Sentence, static_cast<std::uint64_t>(i));
    const int length = 4 + static_cast<int>(rng.below(6));
    Sentence s;
    s.id = i;
    for (int slot = 0; slot < length; ++slot) {
      Index pick;
      if (slot < length - 1 && rng.bernoulli(0.35)) {
        pick = function[rng.below(function.size())];
      } else {
        // Of a few random candidates, take the one whose phones are rarest so far.
        double best = -1.0;
        pick = content[0];
        for (int c = 0; c < 12; ++c) {
          const Index cand = content[rng.below(content.size())];
          double score = 0.0;
          for (const auto& ph : words[cand].phones) score += 1.0 / (1.0 + used[phone_base(ph)]);
          score /= static_cast<double>(words[cand].phones.size());
          if (score > best) { best = score; pick = cand; }
        }
      }
      Word w = words[pick];
      for (const auto& ph : w.phones) used[phone_base(ph)] += 1.0;
      w.text = lower(w.text);
      if (!s.text.empty()) s.text += ' ';
      s.text += w.text;
      s.words.push_back(std::move(w));
    }
    s.text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s.text[0])));
    s.text += '.';
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace fetrans::synth
