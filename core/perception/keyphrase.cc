#include "core/perception/keyphrase.h"

#include <algorithm>
#include <cctype>
#include <span>
#include <sstream>
#include <vector>

namespace vlpg {
namespace {

// Leading word sequences that frame a request rather than name the object, longest first.
constexpr std::string_view kLeadingFrames[] = {"can you please",
                                               "could you please",
                                               "would you please",
                                               "can you",
                                               "could you",
                                               "would you",
                                               "please",
                                               "go and",
                                               "go",
                                               "and",
                                               "did i leave",
                                               "have i left",
                                               "i left",
                                               "where is",
                                               "where's",
                                               "where are",
                                               "wheres",
                                               "show me",
                                               "let me see",
                                               "i want to see",
                                               "take a look at",
                                               "have a look at",
                                               "look at",
                                               "look for",
                                               "find",
                                               "view",
                                               "see",
                                               "check",
                                               "check on",
                                               "watch",
                                               "frame",
                                               "locate",
                                               "navigate to",
                                               "go to",
                                               "move to",
                                               "face",
                                               "turn to",
                                               "point at",
                                               "look around",
                                               "is",
                                               "are"};

constexpr std::string_view kDeterminers[] = {"the",  "my",   "a",    "an",  "our",
                                             "your", "this", "that", "some"};

constexpr std::string_view kTrailing[] = {"on",    "off",  "please",  "now",  "for me",
                                          "again", "open", "running", "there"};

// Words that never name an object on their own: greetings, fillers, pronouns.
constexpr std::string_view kNotObjects[] = {
    "hello",    "hi",         "hey",    "thanks", "thank", "you",    "ok",
    "okay",     "yes",        "no",     "there",  "here",  "it",     "something",
    "anything", "everything", "around", "me",     "robot", "please", "now"};

std::vector<std::string> words_of(std::string_view command) {
  std::string cleaned;
  for (const char c : command) {
    const auto u = static_cast<unsigned char>(c);
    cleaned +=
        (std::isalnum(u) || c == '\'' || c == '-') ? static_cast<char>(std::tolower(u)) : ' ';
  }
  std::istringstream in(cleaned);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// Number of words of 'phrase' when 'words' starts with it at 'at', else 0.
std::size_t match_at(const std::vector<std::string>& words, std::size_t at,
                     std::string_view phrase) {
  const std::vector<std::string> parts = words_of(phrase);
  if (at + parts.size() > words.size()) return 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (words[at + i] != parts[i]) return 0;
  }
  return parts.size();
}

bool strip_leading(const std::vector<std::string>& words, std::size_t& begin,
                   std::span<const std::string_view> phrases) {
  std::size_t best = 0;
  for (const std::string_view p : phrases) best = std::max(best, match_at(words, begin, p));
  begin += best;
  return best > 0;
}

}  // namespace

NoObjectPhrase::NoObjectPhrase(const std::string& command)
    : std::invalid_argument("no object phrase in \"" + command +
                            "\"; name the object, e.g. \"view the stove\"") {}

std::string extract_object_phrase(std::string_view command) {
  const std::vector<std::string> words = words_of(command);
  std::size_t begin = 0;
  while (strip_leading(words, begin, kLeadingFrames) || strip_leading(words, begin, kDeterminers)) {
  }
  std::size_t end = words.size();
  for (bool stripped = true; stripped && end > begin;) {
    stripped = false;
    for (const std::string_view t : kTrailing) {
      const std::vector<std::string> parts = words_of(t);
      if (end - begin > parts.size() && match_at(words, end - parts.size(), t) > 0) {
        end -= parts.size();
        stripped = true;
      }
    }
  }
  std::string phrase;
  bool names_something = false;
  for (std::size_t i = begin; i < end; ++i) {
    phrase += (phrase.empty() ? "" : " ") + words[i];
    names_something = names_something || std::find(std::begin(kNotObjects), std::end(kNotObjects),
                                                   words[i]) == std::end(kNotObjects);
  }
  if (!names_something) throw NoObjectPhrase(std::string(command));
  return phrase;
}

}  // namespace vlpg
