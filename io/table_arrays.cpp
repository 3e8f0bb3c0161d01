#include "io/table_arrays.hpp"

namespace wetdem::io::case_detail {

std::string table_name(const char* array, std::size_t k) { return std::string(array) + "[" + std::to_string(k) + "]"; }

std::string key_list(const std::vector<std::string>& keys)
{
    std::string out;
    for (const std::string& k : keys) out += (out.empty() ? "" : ", ") + k;
    return out;
}

const std::vector<TomlValue>* table_array(const TomlValue& root, const char* name, const CaseReader& reader)
{
    const auto it = root.as_table().find(name);
    if (it == root.as_table().end()) return nullptr;
    const TomlValue& v = it->second;
    const std::string want = std::string("'") + name + "' must be an array of tables, written [[" + name + "]]";
    if (!v.is_array()) reader.fail(located(v), want + " (got " + type_phrase(v) + ")");
    for (const TomlValue& t : v.as_array())
        if (!t.is_table()) reader.fail(located(v), want + " (an element is " + type_phrase(t) + ")");
    return &v.as_array();
}

const TomlValue* field(const TomlValue& table, const std::string& leaf)
{
    const auto it = table.as_table().find(leaf);
    return it == table.as_table().end() ? nullptr : &it->second;
}

std::string renamed_key(std::string message, const std::string& from, const std::string& to)
{
    const std::string a = "'" + from + "'", b = "'" + to + "'";
    for (std::size_t at = message.find(a); at != std::string::npos; at = message.find(a, at + b.size()))
        message.replace(at, a.size(), b);
    return message;
}

}  // namespace wetdem::io::case_detail
