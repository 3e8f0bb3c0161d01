#include "io/case_keys_markdown.hpp"

#include "io/case_keys.hpp"
#include "io/species_tables.hpp"

#include <cctype>
#include <map>
#include <sstream>
#include <vector>

namespace wetdem::io {
namespace {

using case_detail::KeyEntry;
using case_detail::Kind;

std::string type_name(Kind kind)
{
    switch (kind) {
    case Kind::Number: return "number";
    case Kind::Integer: return "integer";
    case Kind::Boolean: return "boolean";
    case Kind::String: return "string";
    case Kind::Vector3: return "[x, y, z]";
    case Kind::Bool3: return "[bool, bool, bool]";
    case Kind::NumberList: return "[number, ...]";
    }
    return "?";
}

/// The TOML table of a dotted key: "drum" for "drum.rpm", "box" for "box.wall_velocity.xlo", "" for "scenario".
std::string table_of(const std::string& key)
{
    const std::size_t dot = key.find('.');
    return dot == std::string::npos ? "" : key.substr(0, dot);
}

/// "6.3e+07" -> "6.3e7", "2.5e-06" -> "2.5e-6": exponents as people write them.
std::string tidy_exponents(const std::string& text)
{
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        out += text[i];
        if (text[i] != 'e' || i + 1 >= text.size()) continue;
        std::size_t j = i + 1;
        if (text[j] == '-') out += text[j++];
        else if (text[j] == '+') ++j;
        while (j + 1 < text.size() && text[j] == '0' && std::isdigit(static_cast<unsigned char>(text[j + 1]))) ++j;
        i = j - 1;
    }
    return out;
}

std::string default_of(const KeyEntry& e, const SimulationSpec& defaults)
{
    if (!e.doc.default_note.empty()) return e.doc.default_note;
    return "`" + tidy_exponents(e.value_text(defaults)) + "`";
}

/// The entries grouped by table, tables in the order of their first key, keys in table order within each.
std::vector<const KeyEntry*> grouped_by_table()
{
    std::vector<std::string> tables;
    std::map<std::string, std::vector<const KeyEntry*>> by_table;
    for (const KeyEntry& e : case_detail::key_table()) {
        const std::string table = table_of(e.key);
        if (by_table.count(table) == 0) tables.push_back(table);
        by_table[table].push_back(&e);
    }
    std::vector<const KeyEntry*> out;
    for (const std::string& t : tables) out.insert(out.end(), by_table[t].begin(), by_table[t].end());
    return out;
}

}  // namespace

const char* const k_table_keys_note =
    "`species[k].<key>` is a key of the k-th `[[species]]` table and `pair[k].<key>` one of the k-th `[[pair]]` "
    "table (k counted from 0 in file order; errors name them so). On the command line "
    "`--set species.<k or name>.<key>=value` and `--set pair.<k>.<key>=value` change a table the case has "
    "(e.g. `--set species.glass.contact_angle=30`, `--set pair.0.friction=0.4`); a `--set` adds no table.";

std::string case_keys_markdown()
{
    const SimulationSpec defaults;
    std::ostringstream md;
    const auto row = [&md](const std::string& key, const std::string& type, const std::string& allowed,
                           const std::string& default_text, const case_detail::KeyDoc& doc) {
        md << "| `" << key << "` | " << type << " | " << allowed << " | " << default_text << " | " << doc.unit << " | "
           << doc.meaning << " |\n";
    };
    md << "| key | type | allowed | default | unit | meaning |\n";
    md << "|---|---|---|---|---|---|\n";
    for (const KeyEntry* e : grouped_by_table()) row(e->key, type_name(e->kind), e->allowed, default_of(*e, defaults), e->doc);
    // the [[species]] keys: its own, then the flat keys' twins, shown as those (a species' radius
    // law starts from the defaults, since [init] gives none with species tables; the rest from
    // [particle] and [liquid])
    for (const case_detail::SpeciesKey& k : case_detail::species_keys()) {
        const std::string key = std::string("species[k].") + k.leaf;
        const case_detail::TableKeyDoc& own = k.own;
        if (*k.flat == '\0') {
            row(key, own.type, own.allowed, own.default_text, own.doc);
            continue;
        }
        const KeyEntry& flat = *case_detail::find_entry(k.flat);
        const bool radius_law = table_of(flat.key) == "init";
        row(key, type_name(flat.kind), flat.allowed, radius_law ? default_of(flat, defaults) : "`" + flat.key + "`'s",
            {flat.doc.unit, "species k's `" + flat.key + "`: " + flat.doc.meaning});
    }
    for (const case_detail::PairKey& k : case_detail::pair_keys())
        row(std::string("pair[k].") + k.leaf, k.doc.type, k.doc.allowed, k.doc.default_text, k.doc.doc);
    md << "\n" << k_table_keys_note << "\n";
    return md.str();
}

}  // namespace wetdem::io
