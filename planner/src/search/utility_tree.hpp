// R's search, compiled: the utility tree of Algorithm 1 (single-player MCTS with UCT)
// over nodes (true state, H's belief), with H's belief update (the contract's rules 1-4
// and :observe), transpositions, dominance and the secondary search's ranking.
//
// The Python code is the specification (proassist/search/mcts.py, expansion.py,
// selection.py, secondary.py; proassist/belief/update.py): the same steps in the same
// order, the same random numbers for the same seed (py_random.hpp), so both give the same
// tree (tests/test_compiled_search.py). H's planner is asked through a callback once per
// projected belief; the node's evaluation (search/evaluation.py's judge) is made here and
// cached by (true state, projected belief), as NodeEvaluator does.
#pragma once
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

#include "../states.hpp"
#include "../task.hpp"
#include "../unary_hmax.hpp"
#include "belief_table.hpp"
#include "py_random.hpp"

namespace pa::search {

using Words = std::vector<Word>;

enum class View { Full = 0, Null = 1, Token = 2, Variant = 3 };

// A node of H's effect tree of a belief variant (ground/nondet.py).
struct EffectNode {
    enum Kind { Sets = 0, Unknown = 1, When = 2, OneOf = 3, All = 4 } kind = Sets;
    Words add, del;  // Sets: add, delete; Unknown: add holds the mask
    std::vector<Term> cond;  // When
    std::vector<int> parts;  // When: one; OneOf, All: several
};

struct RobotAction {
    Action act;
    View view = View::Full;
    int token = -1;  // Token: the index of its ground token
    std::vector<Term> vpre;  // Variant: H's filter
    int veffect = -1;  // Variant: root of its effect tree
    Words observe;  // :observe, all zero when none
    bool observes = false;
};

// A goal R's completions head for (search/completion.py): its terms over R's unary
// relaxed operators, and the additive distance to it, remembered by state.
struct Target {
    bool exists = false;
    bool partial = false;  // a completion that stops short of it is still evaluated
    std::vector<std::vector<int>> goal;
    std::unordered_map<int, double> distance;
};

struct Instance {
    int W = 1;
    std::vector<RobotAction> robot;
    std::vector<std::vector<int>> by_token;  // token -> robot actions emitting it
    std::vector<EffectNode> effects;
    Words mask, free, all_true, any_true;  // projection onto what H reads, world merge
    bool has_side = false;  // R has a side goal; side is its h_max
    UnaryHMax side;  // h_max to R's side goal over R's actions (its operators serve the targets)
    Target side_target;  // R's side goal
    Target help_target;  // the part of G_H R's actions can achieve, and R's side goal
    std::vector<Action> human;  // H's actions, to run her plan in the true state
    std::vector<Term> goal;  // G_H
    std::vector<Term> robot_goal;  // R's side goal (has_robot_goal)
    bool has_robot_goal = false;
    double unassisted = HUGE_VAL;  // C_H(π*_H)

    void finish();  // by_token and sizes checked; call after filling
};

struct Params {
    int budget = 15, iterations = 20000;
    double reward = 1.0, failure_cost = 100.0, epsilon = 0.01, exploration = 8.0, alpha = 0.5;
    bool count_observable_only = false;
    uint64_t seed = 0;
    double time_limit = 0.0;  // seconds; 0: none
    bool guided = true;  // expand towards R's side goal first (search/guidance.py)
    // Ask the planner, before a node's first expansion, about the beliefs of all its
    // children at once, so a pool of planner processes answers them in parallel. The
    // answers are those asked one by one later, so the tree is the same either way.
    bool speculate = false;
    // Q: a round of iterations ends once Q beliefs wait for the planner (mcts.py's run);
    // the leaves waiting hold a virtual loss. 1: one at a time, as Algorithm 1.
    int query_batch = 1;
    // Complete R's side goal from every node that helps H but is not a valid end yet, and
    // what R can do of H's goal from every node that helps her (search/completion.py);
    // the valid ends found are candidate answers.
    bool complete = true;
};

// Why a node is not a valid end (evaluation.py's reasons); Planner: the answer's own.
enum class Reason { None = 0, EmptyBelief = 1, Planner = 2, NotCheaper = 3, MissesGoal = 4, SideGoalOpen = 5 };

struct Answer {  // H's planner on a projected belief
    bool solved = false, cacheable = true;
    double cost = HUGE_VAL;
    std::vector<int> plan;  // H's actions; -1: not one of hers
    int id = -1;  // the caller's name for it
};

struct Evaluation {
    bool success = false, valid = false;
    double cost = HUGE_VAL;
    Reason reason = Reason::None;
    int answer = -1;  // Answer::id, where the planner was asked
    bool in_tree = false;  // some node of the tree has it (not only a completion)
};

// A valid end found by completing R's side goal from a node (complete()).
struct Candidate {
    bool found = false;
    double j = HUGE_VAL, cost = HUGE_VAL;
    int k = 0;
    std::vector<int> path;  // R's actions from the root
};

struct Node {
    Node(int state, int belief, int depth, int k, int parent, int action)
        : state(state), belief(belief), depth(depth), k(k), parent(parent), action(action) {}
    int state, belief, depth, k, parent, action;
    std::vector<std::pair<int, int>> children;  // (action, node), in the order expanded
    std::vector<int> untried;
    std::vector<double> untried_h;
    bool untried_known = false, h_known = false, exhausted = false, speculated = false;
    int visits = 0, pending = 0;  // pending: the round's waiting leaves at or below it
    double utility = 0.0, best_valid = -HUGE_VAL;
    int eval = -1;
};

class UtilityTree {
public:
    // H's planner on projected beliefs (their ids), an answer each: false when the caller
    // wants the search to stop (an error it will raise).
    using Ask = std::function<bool(const std::vector<int>& beliefs, std::vector<Answer>& out)>;
    using Stop = std::function<bool(int iteration)>;  // true: stop now (interrupt, progress)

    UtilityTree(const Instance& inst, const Params& p);

    int add_state(const Word* s) { return states_.intern(s); }
    int add_belief(std::vector<Word> states) { return beliefs_.intern(states); }  // n·W words

    // Algorithm 1 from (root state, root belief); the number of iterations run, -1 when
    // evaluate or stop asked to stop.
    int run(int root_state, int root_belief, const Ask& ask, const Stop& stop);
    // The secondary search (secondary.py): the valid node of least J, -1 for none.
    int best_node(int best_children, bool rank_by_mean) const;

    const Node& node(int i) const { return nodes_[i]; }
    int nodes() const { return int(nodes_.size()); }
    const Word* state(int id) const { return states_.get(id); }
    const BeliefTable& beliefs() const { return beliefs_; }
    int projected(int belief);  // the projected, merged belief the planner is asked about
    const Evaluation& evaluation(int i) const { return evals_[i]; }
    const Candidate& completion() const { return completion_; }
    long generated() const { return generated_; }
    long evaluations() const { return evaluations_; }
    const std::vector<Evaluation>& evaluations_made() const { return evals_; }

private:
    const Instance& inst_;
    Params p_;
    PyRandom rng_;
    UnaryHMax side_;  // the instance's, with scratch space of its own
    Target side_target_, help_target_;  // the instance's, with distances of their own
    StateStore states_;
    BeliefTable beliefs_;
    std::unordered_map<uint64_t, int> table_;  // (state, belief) -> least k in the tree
    std::unordered_map<uint64_t, int> eval_of_;  // (state, projected belief) -> evaluation
    std::unordered_map<int, int> projection_;  // belief -> projected belief
    std::unordered_map<int, Answer> answers_;  // projected belief -> H's planner's answer
    std::unordered_map<int, Answer> failed_;  // the failures met while a round's batch is judged
    bool judging_batch_ = false;
    std::vector<int> round_;  // the projected beliefs the round asks about, in order, each once
    std::unordered_map<int, double> side_h_;  // true state -> h_max to R's side goal
    std::vector<Evaluation> evals_;
    Candidate completion_;
    std::vector<Node> nodes_;
    long generated_ = 0, evaluations_ = 0;
    Words buf_, buf2_;
    std::vector<Word> scratch_;

    static uint64_t key(int a, int b) { return (uint64_t(uint32_t(a)) << 32) | uint32_t(b); }
    bool applicable(const Action& a, int state) const { return holds(a.pre, states_.get(state), inst_.W); }
    int successor(const Action& a, int state);  // the true state's, interned
    int update(int belief, const RobotAction& ra, int true_next);
    void outcomes(int node, const Word* s, std::vector<Words>& out) const;  // (add, del) pairs, flattened
    const std::vector<int>& untried(int n);
    int pick(int n);
    double side_goal_h(int state);
    int expand(int n);
    void speculate(int n);
    bool gather(int belief);
    bool ask_round(const Ask& ask);
    bool evaluate_leaf(int c, const Ask& ask);
    int select(int it);  // -1: only the round's waiting leaves are left
    void pend(int n, int d);
    int select_child(int n, int it) const;
    bool evaluate(int n, const Ask& ask);
    int evaluation_of(int state, int belief, const Ask& ask);  // -1: ask failed
    double distance(Target& target, int state);
    bool revealing(const RobotAction& ra) const;
    bool complete(int c, Target& target, const Ask& ask);
    bool offer(int c, const std::vector<int>& tail, int state, int belief, int k, const Ask& ask);
    bool judge(int state, int belief, int projected, const Ask& ask, Evaluation& ev);
    bool reaches_goal(int state, const std::vector<int>& plan);
    double value(int n) const;
    void backpropagate(int n, double value);
    void mark_exhausted(int n);
    bool dominated(int child, int by) const;
};

}  // namespace pa::search
