#include "episervo/control/law_in_force.h"

namespace episervo {
namespace control {

const char* toString(Law law) {
  switch (law) {
    case Law::Decoupling: return "decoupling";
    case Law::Bounded: return "bounded";
    case Law::Terminal: return "terminal";
    case Law::Hold: return "hold";
    case Law::Stop: return "stop";
    case Law::Depth: return "depth";
    case Law::Pbvs: return "pbvs";
    case Law::Ibvs: return "ibvs";
    case Law::TwoStepEpipoles: return "two_step_epipoles";
    case Law::TwoStepPoints: return "two_step_points";
  }
  return "unknown";
}

const char* toString(Step step) {
  switch (step) {
    case Step::Epipoles: return "epipoles";
    case Step::Depth: return "depth";
    case Step::DepthUnobservable: return "depth_unobservable";
  }
  return "unknown";
}

}  // namespace control
}  // namespace episervo
