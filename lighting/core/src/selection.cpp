#include "previs/core/selection.hpp"

#include <algorithm>
#include <charconv>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "previs/core/rig_edit.hpp"
#include "previs/core/text.hpp"

namespace previs {

namespace {

constexpr int kMaxSpan = 10000;              // fixtures one range names, cells one cell range
constexpr std::size_t kMaxMembers = 100000;  // members a selection builds, in all

// A piece of a selection word: a sign or comma, "thru", "group", or a number ("101", "101-104",
// "301.2", "301.1-8"); `word` is the index of the word it came from.
struct Token {
    std::string_view text;
    std::size_t word = 0;
};

bool starts_with_digit(std::string_view s) { return !s.empty() && s.front() >= '0' && s.front() <= '9'; }

// The tokens of the selection words at the start of `words`: signs and commas split off (a "-"
// inside a number is a range, as in "101-104"); the first word that is not a selection word ends it.
std::vector<Token> selection_tokens(std::span<const std::string_view> words) {
    std::vector<Token> tokens;
    for (std::size_t w = 0; w < words.size(); ++w) {
        const std::string_view word = words[w];
        if (word == "thru" || word == "group") {
            tokens.push_back({word, w});
            continue;
        }
        std::vector<Token> pieces;
        bool selection_word = true;
        std::size_t i = 0;
        while (i < word.size()) {
            if (word[i] == '+' || word[i] == ',' || word[i] == '-') {
                pieces.push_back({word.substr(i, 1), w});
                ++i;
                continue;
            }
            const std::size_t end = std::min(word.find_first_of("+,", i), word.size());
            const std::string_view piece = word.substr(i, end - i);
            if (!starts_with_digit(piece)) {
                selection_word = false;
                break;
            }
            pieces.push_back({piece, w});
            i = end;
        }
        if (!selection_word) break;
        tokens.insert(tokens.end(), pieces.begin(), pieces.end());
    }
    return tokens;
}

std::optional<int> fixture_number(std::string_view s) { return whole_number(s, 1, kMaxFixtureNumber); }

// "101", "101-104", "301.2", "301.1-8" as a term.
Result<SelectionTerm> number_term(std::string_view text) {
    const auto refused = [&] {
        return fail("expected a fixture number such as 101, 101-104 or 301.2, got " + in_quotes(text));
    };
    const std::size_t dot = text.find('.');
    const std::size_t dash = text.find('-');
    if (dot == std::string_view::npos) {
        const auto first = fixture_number(text.substr(0, dash));
        const auto last = dash == std::string_view::npos ? first : fixture_number(text.substr(dash + 1));
        if (!first || !last) return refused();
        if (std::abs(*last - *first) >= kMaxSpan)
            return fail(in_quotes(text) + " spans more than " + std::to_string(kMaxSpan) + " fixtures");
        return FixtureRange{*first, *last};
    }
    if (dash != std::string_view::npos && dash < dot) return refused();
    const auto fixture = fixture_number(text.substr(0, dot));
    const std::string_view cells = text.substr(dot + 1);
    const std::size_t cell_dash = cells.find('-');
    const auto first = whole_number(cells.substr(0, cell_dash), 1, kMaxSpan);
    const auto last =
        cell_dash == std::string_view::npos ? first : whole_number(cells.substr(cell_dash + 1), 1, kMaxSpan);
    if (!fixture || !first || !last || *last < *first) return refused();
    return CellRange{*fixture, *first, *last};
}

bool is_sign(std::string_view t) { return t == "+" || t == "-" || t == ","; }

std::uint64_t key(const CellRef& c) { return (std::uint64_t(c.fixture) << 24) | (c.cell ? *c.cell + 1 : 0); }

// The selection being built: members in order, each once.
class Building {
public:
    explicit Building(std::span<const CellRef> start) {
        for (const CellRef& c : start) add(c);
    }
    void add(const CellRef& c) {
        if (keys_.insert(key(c)).second) members_.push_back(c);
    }
    // A whole fixture takes its cells with it.
    void remove(const CellRef& c) {
        std::erase_if(members_, [&](const CellRef& m) {
            const bool gone = m.fixture == c.fixture && (!c.cell || m.cell == c.cell);
            if (gone) keys_.erase(key(m));
            return gone;
        });
    }
    std::size_t size() const { return members_.size(); }
    std::vector<CellRef> take() { return std::move(members_); }

private:
    std::vector<CellRef> members_;
    std::unordered_set<std::uint64_t> keys_;
};

// Each member a term names, in its order (a range in its direction).
Result<std::vector<CellRef>> term_members(const Rig& rig, const std::unordered_map<int, std::size_t>& in_rig,
                                          const SelectionTerm& term, const GroupMembers& groups) {
    std::vector<CellRef> out;
    if (const auto* range = std::get_if<FixtureRange>(&term)) {
        const int step = range->last >= range->first ? 1 : -1;
        for (int n = range->first;; n += step) {
            out.push_back({in_rig.at(n), std::nullopt});
            if (n == range->last) break;
        }
        return out;
    }
    if (const auto* cells = std::get_if<CellRange>(&term)) {
        const std::size_t i = in_rig.at(cells->fixture);
        const std::size_t count = rig.types[rig.fixtures[i].type].cells.size();
        if (count == 0) return fail("fixture " + std::to_string(cells->fixture) + " has no cells");
        if (std::size_t(cells->last) > count)
            return fail("fixture " + std::to_string(cells->fixture) + " has no cell " + std::to_string(cells->last) +
                        " (cells 1-" + std::to_string(count) + ")");
        for (int k = cells->first; k <= cells->last; ++k) out.push_back({i, std::size_t(k - 1)});
        return out;
    }
    const int number = std::get<GroupSelection>(term).number;
    if (!groups) return fail("no group " + std::to_string(number));
    return groups(number);
}

}  // namespace

Result<ParsedSelection> parse_selection(std::span<const std::string_view> words) {
    const std::vector<Token> tokens = selection_tokens(words);
    if (tokens.empty()) return ParsedSelection{};
    const std::size_t used = tokens.back().word + 1;
    // What follows token k, for a refusal: the next token, the next word, or the line's end.
    const auto after = [&](std::size_t k) {
        if (k + 1 < tokens.size()) return in_quotes(tokens[k + 1].text);
        return used < words.size() ? in_quotes(words[used]) : std::string("the end of the line");
    };
    SelectionExpr expr;
    std::size_t k = 0;
    bool remove = false;
    if (tokens[0].text == "+" || tokens[0].text == "-") {
        expr.extends = true;
        remove = tokens[0].text == "-";
        ++k;
        if (k == tokens.size())
            return fail("expected a fixture number after " + in_quotes(tokens[0].text) + ", got " + after(0));
    }
    while (k < tokens.size()) {
        const std::string_view t = tokens[k].text;
        if (t == "group") {
            const auto number =
                k + 1 < tokens.size() ? whole_number(tokens[k + 1].text, 1, kMaxFixtureNumber) : std::nullopt;
            if (!number) return fail("expected a group number after \"group\", got " + after(k));
            expr.steps.push_back({remove, GroupSelection{*number}});
            k += 2;
        } else if (starts_with_digit(t)) {
            auto term = number_term(t);
            if (!term) return std::unexpected(term.error());
            ++k;
            if (k < tokens.size() && tokens[k].text == "thru") {
                const auto* single = std::get_if<FixtureRange>(&*term);
                if (!single || single->first != single->last || t.find('-') != std::string_view::npos)
                    return fail("\"thru\" must follow one fixture number, as in \"101 thru 108\", not " + in_quotes(t));
                const auto last = k + 1 < tokens.size() ? fixture_number(tokens[k + 1].text) : std::nullopt;
                if (!last) return fail("expected a fixture number after \"thru\", got " + after(k));
                if (std::abs(*last - single->first) >= kMaxSpan)
                    return fail(in_quotes(t) + " thru " + in_quotes(tokens[k + 1].text) + " spans more than " +
                                std::to_string(kMaxSpan) + " fixtures");
                term = FixtureRange{single->first, *last};
                k += 2;
            }
            expr.steps.push_back({remove, *term});
        } else {
            return fail("expected a fixture number, got " + in_quotes(t));
        }
        remove = false;
        if (k == tokens.size()) break;
        if (is_sign(tokens[k].text)) {
            remove = tokens[k].text == "-";
            if (k + 1 == tokens.size())
                return fail("expected a fixture number after " + in_quotes(tokens[k].text) + ", got " + after(k));
            ++k;
        }
    }
    return ParsedSelection{std::move(expr), used};
}

Result<std::vector<CellRef>> resolve_selection(const Rig& rig, const SelectionExpr& expr,
                                               std::span<const CellRef> current, const GroupMembers& groups) {
    std::unordered_map<int, std::size_t> in_rig;
    for (std::size_t i = 0; i < rig.fixtures.size(); ++i) in_rig.emplace(rig.fixtures[i].number, i);
    // Every number the rig lacks, in one refusal.
    std::vector<int> missing;
    for (const SelectionStep& s : expr.steps) {
        if (const auto* range = std::get_if<FixtureRange>(&s.term)) {
            for (int n = std::min(range->first, range->last); n <= std::max(range->first, range->last); ++n)
                if (!in_rig.contains(n)) missing.push_back(n);
        } else if (const auto* cells = std::get_if<CellRange>(&s.term)) {
            if (!in_rig.contains(cells->fixture)) missing.push_back(cells->fixture);
        }
    }
    if (!missing.empty()) {
        const std::string list = format_fixture_numbers(missing);
        const bool one = list.find_first_of(",-") == std::string::npos;
        return fail("no fixture" + std::string(one ? " " : "s ") + excerpt(list, kQuotedBytes) + " in the rig");
    }
    Building building(expr.extends ? current : std::span<const CellRef>{});
    for (const SelectionStep& s : expr.steps) {
        auto members = term_members(rig, in_rig, s.term, groups);
        if (!members) return std::unexpected(members.error());
        for (const CellRef& c : *members) s.remove ? building.remove(c) : building.add(c);
        if (building.size() > kMaxMembers) return fail("more than " + std::to_string(kMaxMembers) + " selected");
    }
    return building.take();
}

std::vector<std::size_t> fixtures_of(std::span<const CellRef> selection) {
    std::vector<std::size_t> out;
    std::unordered_set<std::size_t> seen;
    for (const CellRef& c : selection)
        if (seen.insert(c.fixture).second) out.push_back(c.fixture);
    return out;
}

std::vector<CellRef> follow_rig(std::span<const CellRef> selection,
                                std::span<const std::optional<std::size_t>> previous, bool new_fixtures) {
    std::vector<CellRef> out;
    std::unordered_map<std::size_t, std::size_t> now_at;  // a fixture's index before -> now
    for (std::size_t i = 0; i < previous.size(); ++i) {
        if (previous[i]) now_at.emplace(*previous[i], i);
        else if (new_fixtures) out.push_back({i, std::nullopt});
    }
    if (!out.empty()) return out;
    for (const CellRef& c : selection)
        if (const auto it = now_at.find(c.fixture); it != now_at.end()) out.push_back({it->second, c.cell});
    return out;
}

}  // namespace previs
