#pragma once
/// @file phonetics.hpp
/// Sentences as ARPAbet phones: a built-in lexicon of a few hundred common English words,
/// phone classes and durations, and phoneme-balanced pseudo-sentences drawn from the lexicon.

#include <cstdint>
#include <string>
#include <vector>

#include "fetrans/core/types.hpp"

namespace fetrans::synth {

/// Broad phone classes, which set the duration statistics.
enum class PhoneClass { Silence, Vowel, Diphthong, Stop, Affricate, Fricative, Nasal, Liquid, Glide, Aspirate };

/// Viseme classes: the articulatory targets of the lips and jaw.
enum class Viseme {
  Rest, Bilabial, Labiodental, Dental, Alveolar, Sibilant, Postalveolar, Velar, Glottal,
  Rhotic, LabialGlide, PalatalGlide, Lateral,
  CloseFront, NearFront, MidFront, OpenFront, Open, Mid, OpenRounded, NearRounded, CloseRounded,
  Rhotacised, DiphthongAY, DiphthongAW, DiphthongOY, DiphthongEY, DiphthongOW
};

/// What the generator knows of one ARPAbet phone (without stress digit).
struct PhoneInfo {
  const char* symbol;
  PhoneClass phone_class;
  Viseme viseme;
  double duration_s;  ///< mean duration in neutral speech, seconds
};

/// The phone table entry for `phone` ("AH1", "AH" and "ah" all work); InvalidArgument when it is
/// not an ARPAbet phone.
const PhoneInfo& phone_info(const std::string& phone);

/// The 39 ARPAbet phones (no silence).
const std::vector<std::string>& arpabet_phones();

/// Stress of a vowel from its digit: 0 unstressed, 1 primary, 2 secondary; -1 for consonants.
int phone_stress(const std::string& phone);

/// The phone without its stress digit ("AH1" -> "AH").
std::string phone_base(const std::string& phone);

/// One word: its spelling and its phones (ARPAbet with stress digits).
struct Word {
  std::string text;
  std::vector<std::string> phones;
  bool function_word = false;  ///< articles, pronouns, auxiliaries...: reduced in running speech
};

/// One sentence of the corpus.
struct Sentence {
  int id = 0;
  std::string text;
  std::vector<Word> words;
};

/// The built-in lexicon, in alphabetical order.
const std::vector<Word>& lexicon();

/// The lexicon entry of `word` (case-insensitive); InvalidArgument naming the word when absent.
const Word& lookup_word(const std::string& word);

/// A sentence from text made of lexicon words (spaces and punctuation separate words).
Sentence sentence_from_text(int id, const std::string& text);

/// `count` phoneme-balanced pseudo-sentences (4 to 9 lexicon words; each word chosen to cover
/// the phones least used so far). Sentence i depends only on the seed and sentences 0..i-1, so
/// a shorter list is a prefix of a longer one.
std::vector<Sentence> make_sentences(std::uint64_t seed, int count);

}  // namespace fetrans::synth
