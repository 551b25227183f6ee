#include "collocation/ipopt_problem.h"

#include <algorithm>
#include <cmath>

namespace stride {

const char* ipoptStatusName(Ipopt::SolverReturn s) {
    using namespace Ipopt;
    switch (s) {
        case SUCCESS: return "Optimal Solution Found";
        case MAXITER_EXCEEDED: return "Maximum Number of Iterations Exceeded";
        case CPUTIME_EXCEEDED: return "Maximum CPU Time Exceeded";
        case STOP_AT_TINY_STEP: return "Search Direction is becoming Too Small";
        case STOP_AT_ACCEPTABLE_POINT: return "Solved To Acceptable Level";
        case LOCAL_INFEASIBILITY: return "Converged to a point of local infeasibility";
        case USER_REQUESTED_STOP: return "Stopping optimization at current point as requested by user";
        case FEASIBLE_POINT_FOUND: return "Feasible point found";
        case DIVERGING_ITERATES: return "Iterates diverging";
        case RESTORATION_FAILURE: return "Restoration Failed";
        case ERROR_IN_STEP_COMPUTATION: return "Error in step computation";
        case INVALID_NUMBER_DETECTED: return "Invalid number in NLP function or derivative detected";
        case TOO_FEW_DEGREES_OF_FREEDOM: return "Problem has too few degrees of freedom";
        case INVALID_OPTION: return "Invalid option";
        case OUT_OF_MEMORY: return "Not enough memory";
        default: return "Internal error";
    }
}

const std::vector<double>& IpoptProblem::at(const Ipopt::Number* x) {
    work_.assign(x, x + t_.numVariables());
    return work_;
}

bool IpoptProblem::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnzJac, Ipopt::Index& nnzHess,
                                IndexStyleEnum& style) {
    n = t_.numVariables();
    m = t_.numConstraints();
    nnzJac = static_cast<Ipopt::Index>(t_.jacobianStructure().size());
    nnzHess = 0;
    style = C_STYLE;
    return true;
}

bool IpoptProblem::get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m,
                                   Ipopt::Number* gl, Ipopt::Number* gu) {
    const double big = 1e19;  // IPOPT's infinity (nlp_lower/upper_bound_inf)
    for (Ipopt::Index i = 0; i < n; ++i) {
        xl[i] = std::max(-big, t_.lowerBounds()[i]);
        xu[i] = std::min(big, t_.upperBounds()[i]);
    }
    for (Ipopt::Index i = 0; i < m; ++i) {
        gl[i] = std::max(-big, t_.constraintLower()[i]);
        gu[i] = std::min(big, t_.constraintUpper()[i]);
    }
    return true;
}

bool IpoptProblem::get_starting_point(Ipopt::Index n, bool initX, Ipopt::Number* x, bool initZ, Ipopt::Number*,
                                      Ipopt::Number*, Ipopt::Index, bool initLambda, Ipopt::Number*) {
    if (initZ || initLambda) return false;
    if (initX) std::copy(guess_.begin(), guess_.begin() + n, x);
    return true;
}

bool IpoptProblem::get_scaling_parameters(Ipopt::Number& objScaling, bool& useX, Ipopt::Index n,
                                          Ipopt::Number* xScaling, bool& useG, Ipopt::Index m,
                                          Ipopt::Number* gScaling) {
    objScaling = 1.0 / t_.objectiveScale();
    useX = true;
    for (Ipopt::Index i = 0; i < n; ++i) xScaling[i] = 1.0 / t_.variableScales()[i];
    useG = true;
    for (Ipopt::Index i = 0; i < m; ++i) gScaling[i] = 1.0 / t_.constraintScales()[i];
    return true;
}

bool IpoptProblem::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) {
    f = t_.objective(at(x));
    return std::isfinite(f);
}

bool IpoptProblem::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad) {
    std::vector<double> g;
    t_.objectiveGradient(at(x), g);
    std::copy(g.begin(), g.end(), grad);
    return std::all_of(grad, grad + n, [](double v) { return std::isfinite(v); });
}

bool IpoptProblem::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) {
    std::vector<double> v;
    t_.constraints(at(x), v);
    std::copy(v.begin(), v.end(), g);
    return std::all_of(g, g + m, [](double e) { return std::isfinite(e); });
}

bool IpoptProblem::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index nnz,
                              Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
    if (!values) {
        const auto& s = t_.jacobianStructure();
        for (Ipopt::Index i = 0; i < nnz; ++i) {
            iRow[i] = s[i].row;
            jCol[i] = s[i].col;
        }
        return true;
    }
    std::vector<double> v;
    t_.jacobianValues(at(x), v);
    std::copy(v.begin(), v.end(), values);
    return std::all_of(values, values + nnz, [](double e) { return std::isfinite(e); });
}

bool IpoptProblem::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number,
                                         Ipopt::Number infPr, Ipopt::Number infDu, Ipopt::Number, Ipopt::Number,
                                         Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Index,
                                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
    out_.iterations = iter;
    out_.primalInfeasibility = infPr;
    out_.dualInfeasibility = infDu;
    if (maxWall_ > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() > maxWall_) {
        out_.stoppedByWallTime = true;
        return false;
    }
    return true;
}

void IpoptProblem::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                                     const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                                     const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number obj,
                                     const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
    out_.status = status;
    out_.x.assign(x, x + n);
    out_.objective = obj;
}

}  // namespace stride
