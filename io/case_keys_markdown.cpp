#include "io/case_keys_markdown.hpp"

#include "io/case_keys.hpp"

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

std::string case_keys_markdown()
{
    const SimulationSpec defaults;
    std::ostringstream md;
    md << "| key | type | allowed | default | unit | meaning |\n";
    md << "|---|---|---|---|---|---|\n";
    for (const KeyEntry* e : grouped_by_table()) {
        md << "| `" << e->key << "` | " << type_name(e->kind) << " | " << e->allowed << " | " << default_of(*e, defaults)
           << " | " << e->doc.unit << " | " << e->doc.meaning << " |\n";
    }
    return md.str();
}

}  // namespace wetdem::io
