#include "learner/language/task_model.hpp"

#include <algorithm>
#include <array>
#include <set>

namespace clicker::learner::language {

namespace {

constexpr std::array<const char*, 5> colours{"blue", "green", "magenta", "red", "yellow"};
constexpr std::array<const char*, 4> shapes{"chair", "bag", "backpack", "basket"};

std::string capitalised(const char* word)
{
    std::string s(word);
    if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') {
        s[0] = static_cast<char>(s[0] - 'a' + 'A');
    }
    return s;
}

bool strictly_inside(const cleanup::Rect& r, int x, int y)
{
    return x > r.left && x < r.right && y > r.bottom && y < r.top;
}

bool inside_or_on_border(const cleanup::Rect& r, int x, int y)
{
    return x >= r.left && x <= r.right && y >= r.bottom && y <= r.top;
}

Proposition prop(std::string name, std::vector<std::string> classes, std::vector<std::string> objects)
{
    return Proposition{std::move(name), std::move(classes), std::move(objects)};
}

// 0: no object of p is in `vars`; 1: some but not all; 2: all (TaskModule.varMembership).
int membership(const Proposition& p, const std::set<std::string>& vars)
{
    bool any = false;
    bool all = true;
    for (const std::string& o : p.objects) {
        if (vars.count(o) != 0) {
            any = true;
        } else {
            all = false;
        }
    }
    if (all) {
        return 2;
    }
    return any ? 1 : 0;
}

std::size_t components(const Proposition& p)
{
    return 1 + p.objects.size();
}

// Every non-empty subset of `source` (each in source order) whose components
// add up to at most `budget`. Supersets only add components, so subsets over
// the budget would be dropped anyway; not generating them keeps crowded
// states (many blocks in one room) tractable.
void bounded_subsets(const std::vector<Proposition>& source, std::size_t from, std::size_t budget,
                     std::vector<Proposition>& current, std::vector<std::vector<Proposition>>& out)
{
    for (std::size_t j = from; j < source.size(); ++j) {
        const std::size_t cost = components(source[j]);
        if (cost > budget) {
            continue;
        }
        current.push_back(source[j]);
        out.push_back(current);
        bounded_subsets(source, j + 1, budget - cost, current, out);
        current.pop_back();
    }
}

std::vector<std::vector<Proposition>> subsets(const std::vector<Proposition>& source, std::size_t budget)
{
    std::vector<std::vector<Proposition>> out;
    std::vector<Proposition> current;
    bounded_subsets(source, 0, budget, current, out);
    return out;
}

// The same over indices into `source`.
void bounded_index_subsets(const std::vector<Proposition>& source, std::size_t from, std::size_t budget,
                           std::vector<std::size_t>& current, std::vector<std::vector<std::size_t>>& out)
{
    for (std::size_t j = from; j < source.size(); ++j) {
        const std::size_t cost = components(source[j]);
        if (cost > budget) {
            continue;
        }
        current.push_back(j);
        out.push_back(current);
        bounded_index_subsets(source, j + 1, budget - cost, current, out);
        current.pop_back();
    }
}

void append(std::vector<Proposition>& to, const std::vector<Proposition>& from)
{
    to.insert(to.end(), from.begin(), from.end());
}

bool satisfied(const cleanup::Layout& state, const Proposition& goal)
{
    for (const Proposition& p : true_propositions(state)) {
        if (p == goal) {
            return true;
        }
    }
    return false;
}

} // namespace

std::vector<Proposition> true_propositions(const cleanup::Layout& s)
{
    std::vector<Proposition> out;
    const cleanup::Agent& a = s.agent;
    for (const cleanup::Room& r : s.rooms) {
        if (strictly_inside(r.bounds, a.x, a.y)) {
            out.push_back(prop("agentInRoom", {"agent", "room"}, {a.name, r.name}));
        }
    }
    for (const cleanup::Block& b : s.blocks) {
        for (const cleanup::Room& r : s.rooms) {
            if (strictly_inside(r.bounds, b.x, b.y)) {
                out.push_back(prop("blockInRoom", {"block", "room"}, {b.name, r.name}));
            }
        }
    }
    for (const cleanup::Door& d : s.doors) {
        if (inside_or_on_border(d.bounds, a.x, a.y)) {
            out.push_back(prop("agentInDoor", {"agent", "door"}, {a.name, d.name}));
        }
    }
    for (const cleanup::Block& b : s.blocks) {
        for (const cleanup::Door& d : s.doors) {
            if (inside_or_on_border(d.bounds, b.x, b.y)) {
                out.push_back(prop("blockInDoor", {"block", "door"}, {b.name, d.name}));
            }
        }
    }
    for (const char* c : colours) {
        for (const cleanup::Room& r : s.rooms) {
            if (r.color == c) {
                out.push_back(prop("roomIs" + capitalised(c), {"room"}, {r.name}));
            }
        }
        for (const cleanup::Block& b : s.blocks) {
            if (b.color == c) {
                out.push_back(prop("blockIs" + capitalised(c), {"block"}, {b.name}));
            }
        }
    }
    for (const char* sh : shapes) {
        for (const cleanup::Block& b : s.blocks) {
            if (b.shape == sh) {
                out.push_back(prop("shape" + capitalised(sh), {"block"}, {b.name}));
            }
        }
    }
    return out;
}

const std::vector<LiftedTask>& lifted_tasks()
{
    static const std::vector<LiftedTask> all{LiftedTask::agent_in_room, LiftedTask::block_in_room};
    return all;
}

Proposition lifted_proposition(LiftedTask l)
{
    if (l == LiftedTask::agent_in_room) {
        return prop("agentInRoom", {"agent", "room"}, {"?agent", "?room"});
    }
    return prop("blockInRoom", {"block", "room"}, {"?block", "?room"});
}

std::size_t component_count(const Constraint& c)
{
    std::size_t n = 0;
    for (const Proposition& p : c) {
        n += 1 + p.objects.size();
    }
    return n;
}

std::vector<Constraint> binding_constraints(const cleanup::Layout& state, const Proposition& goal,
                                            std::size_t max_components)
{
    const std::set<std::string> bound(goal.objects.begin(), goal.objects.end());
    std::vector<Proposition> pure;
    std::vector<Proposition> connective;
    std::vector<Proposition> unused;
    for (Proposition& p : true_propositions(state)) {
        switch (membership(p, bound)) {
        case 2: pure.push_back(std::move(p)); break;
        case 1: connective.push_back(std::move(p)); break;
        default: unused.push_back(std::move(p)); break;
        }
    }

    std::vector<Constraint> out;
    const auto keep = [&](Constraint c) {
        if (component_count(c) <= max_components) {
            out.push_back(std::move(c));
        }
    };
    out.emplace_back(); // the empty constraint
    const std::vector<std::vector<Proposition>> pure_sets = subsets(pure, max_components);
    for (const auto& p : pure_sets) {
        keep(p);
    }

    // For each connective proposition, the unused propositions all of whose
    // objects are bound or mentioned by it.
    std::vector<std::vector<Proposition>> extensions;
    for (const Proposition& cp : connective) {
        std::set<std::string> extended = bound;
        extended.insert(cp.objects.begin(), cp.objects.end());
        std::vector<Proposition> ext;
        for (const Proposition& u : unused) {
            if (membership(u, extended) == 2) {
                ext.push_back(u);
            }
        }
        extensions.push_back(std::move(ext));
    }

    std::vector<std::vector<std::size_t>> connection_sets;
    {
        std::vector<std::size_t> current;
        bounded_index_subsets(connective, 0, max_components, current, connection_sets);
    }
    for (const std::vector<std::size_t>& chosen : connection_sets) {
        std::vector<Proposition> connections;
        std::vector<Proposition> candidates; // concatenated, duplicates kept as the study code did
        for (const std::size_t j : chosen) {
            connections.push_back(connective[j]);
            append(candidates, extensions[j]);
        }
        std::set<std::string> new_objects;
        for (const Proposition& c : connections) {
            for (const std::string& o : c.objects) {
                if (bound.count(o) == 0) {
                    new_objects.insert(o);
                }
            }
        }
        const std::size_t used = component_count(connections);
        for (const auto& extension : subsets(candidates, max_components - used)) {
            std::set<std::string> unseen = new_objects;
            for (const Proposition& p : extension) {
                for (const std::string& o : p.objects) {
                    unseen.erase(o);
                }
            }
            if (!unseen.empty()) {
                continue; // a connection whose new objects nothing describes says nothing
            }
            Constraint alone = connections;
            append(alone, extension);
            keep(alone);
            for (const auto& p : pure_sets) {
                Constraint c = p;
                append(c, connections);
                append(c, extension);
                keep(std::move(c));
            }
        }
    }
    return out;
}

std::vector<TaskGrounding> task_groundings(const cleanup::Layout& state, std::size_t max_components)
{
    std::vector<TaskGrounding> out;
    const double p_lifted = 1.0 / static_cast<double>(lifted_tasks().size());
    for (const LiftedTask l : lifted_tasks()) {
        std::vector<Proposition> goals;
        if (l == LiftedTask::agent_in_room) {
            for (const cleanup::Room& r : state.rooms) {
                goals.push_back(prop("agentInRoom", {"agent", "room"}, {state.agent.name, r.name}));
            }
        } else {
            for (const cleanup::Block& b : state.blocks) {
                for (const cleanup::Room& r : state.rooms) {
                    goals.push_back(prop("blockInRoom", {"block", "room"}, {b.name, r.name}));
                }
            }
        }
        std::vector<TaskGrounding> of_l;
        for (Proposition& g : goals) {
            if (satisfied(state, g)) {
                continue;
            }
            TaskGrounding t;
            t.lifted = l;
            t.name = g.name + "(" + g.objects[0] + ", " + g.objects[1] + ")";
            t.constraints = binding_constraints(state, g, max_components);
            t.goal = std::move(g);
            t.lifted_probability = p_lifted;
            of_l.push_back(std::move(t));
        }
        for (TaskGrounding& t : of_l) {
            t.grounding_probability = 1.0 / static_cast<double>(of_l.size());
            out.push_back(std::move(t));
        }
    }
    return out;
}

std::vector<std::string> machine_sentence(LiftedTask l, const Constraint& c)
{
    std::vector<std::string> tokens;
    const auto add = [&](const Proposition& p) {
        tokens.push_back(p.name);
        tokens.insert(tokens.end(), p.classes.begin(), p.classes.end());
    };
    add(lifted_proposition(l));
    for (const Proposition& p : c) {
        add(p);
    }
    return tokens;
}

} // namespace clicker::learner::language
