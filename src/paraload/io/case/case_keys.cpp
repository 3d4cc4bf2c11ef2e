#include "paraload/io/case/case_keys.hpp"

#include "paraload/input/schema.hpp"

namespace paraload {

const std::vector<CaseKey>& case_keys() {
    static const std::vector<CaseKey> keys = [] {
        std::vector<CaseKey> v;
        for (const InputRow* r : deck_order()) {
            KeyKind kind = KeyKind::quantity;
            switch (r->kind) {
                case InputKind::text:
                    kind = KeyKind::text;
                    break;
                case InputKind::real:
                    kind = KeyKind::quantity;
                    break;
                case InputKind::integer:
                    kind = KeyKind::count;
                    break;
                case InputKind::column:
                    kind = KeyKind::series;
                    break;
                case InputKind::grid:
                    kind = KeyKind::grid;
                    break;
                case InputKind::flag:
                case InputKind::triggers:
                    continue;  // the opening's: not in a deck, nor in deck_order()
            }
            v.push_back({r->path, r->fortran, kind, r->dimension, r->comment});
        }
        return v;
    }();
    return keys;
}

const CaseKey* case_key_at(std::string_view path) {
    for (const auto& k : case_keys())
        if (k.path == path) return &k;
    return nullptr;
}

const CaseKey* case_key_of(std::string_view fortran_name) {
    for (const auto& k : case_keys())
        if (k.fortran == fortran_name) return &k;
    return nullptr;
}

}  // namespace paraload
