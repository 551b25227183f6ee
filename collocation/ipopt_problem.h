// The transcription as IPOPT's TNLP: bounds, the guess, values, the sparse
// Jacobian, user scaling (each variable and constraint by its typical
// magnitude), and a wall-time stop in the iteration callback. The Hessian is
// IPOPT's limited-memory approximation (no eval_h).
#pragma once
#include <IpTNLP.hpp>

#include <chrono>
#include <string>
#include <vector>

#include "collocation/transcription.h"

namespace stride {

struct IpoptOutcome {
    Ipopt::SolverReturn status = Ipopt::INTERNAL_ERROR;
    std::vector<double> x;
    double objective = 0;
    int iterations = 0;
    double primalInfeasibility = 0, dualInfeasibility = 0;
    bool stoppedByWallTime = false;
};

class IpoptProblem : public Ipopt::TNLP {
public:
    IpoptProblem(Transcription& t, std::vector<double> guess, double maxWallSeconds)
        : t_(t), guess_(std::move(guess)), maxWall_(maxWallSeconds), start_(std::chrono::steady_clock::now()) {}
    const IpoptOutcome& outcome() const { return out_; }

    bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnzJac, Ipopt::Index& nnzHess,
                      IndexStyleEnum& style) override;
    bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m, Ipopt::Number* gl,
                         Ipopt::Number* gu) override;
    bool get_starting_point(Ipopt::Index n, bool initX, Ipopt::Number* x, bool initZ, Ipopt::Number* zL,
                            Ipopt::Number* zU, Ipopt::Index m, bool initLambda, Ipopt::Number* lambda) override;
    bool get_scaling_parameters(Ipopt::Number& objScaling, bool& useX, Ipopt::Index n, Ipopt::Number* xScaling,
                                bool& useG, Ipopt::Index m, Ipopt::Number* gScaling) override;
    bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool newX, Ipopt::Number& f) override;
    bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool newX, Ipopt::Number* grad) override;
    bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool newX, Ipopt::Index m, Ipopt::Number* g) override;
    bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool newX, Ipopt::Index m, Ipopt::Index nnz,
                    Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
    bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj,
                               Ipopt::Number infPr, Ipopt::Number infDu, Ipopt::Number mu, Ipopt::Number dNorm,
                               Ipopt::Number regularization, Ipopt::Number alphaDu, Ipopt::Number alphaPr,
                               Ipopt::Index lsTrials, const Ipopt::IpoptData* data,
                               Ipopt::IpoptCalculatedQuantities* cq) override;
    void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                           const Ipopt::Number* zL, const Ipopt::Number* zU, Ipopt::Index m,
                           const Ipopt::Number* g, const Ipopt::Number* lambda, Ipopt::Number obj,
                           const Ipopt::IpoptData* data, Ipopt::IpoptCalculatedQuantities* cq) override;

private:
    const std::vector<double>& at(const Ipopt::Number* x);
    Transcription& t_;
    std::vector<double> guess_, x_, work_;
    double maxWall_;
    std::chrono::steady_clock::time_point start_;
    IpoptOutcome out_;
};

// IPOPT's name for a status ("Solve_Succeeded", "Maximum_Iterations_Exceeded", ...).
const char* ipoptStatusName(Ipopt::SolverReturn s);

}  // namespace stride
