// SPDX-License-Identifier: Apache-2.0
#include "workload/agent/problem_methods.hpp"

namespace emo::workload {

namespace {

using A = Appraisal;
using P = ProblemType;
using R = Response;

// An alternative at every stage of a service: the robot may break off to look after its battery
// (how low it is, how far it still has to go, how hard its motors work) instead of going on.
constexpr Decision CheckBattery = {"Check Battery", R::Monitor, P::Count, 0, 3,
                                   {A::BatteryLevel, A::DistanceToGoal, A::MotorLoad}};

constexpr Method Methods[ProblemTypeCount] = {
    {"Transportation", false, 0.f, 4,
     {Stage{2, {{"Go To Pickup", R::Spawn, P::Displacement, 1, 3,
                 {A::RequestPriority, A::DistanceToGoal, A::BatteryLevel}},
                CheckBattery}},
      Stage{2, {{"Pick Load", R::Spawn, P::Manipulation, 1, 2,
                 {A::LoadSecurity, A::LocalizationQuality}},
                CheckBattery}},
      Stage{2, {{"Go To Drop", R::Spawn, P::Displacement, 1, 3,
                 {A::DistanceToGoal, A::BatteryLevel, A::LoadSecurity}},
                CheckBattery}},
      Stage{2, {{"Drop Load", R::Spawn, P::Manipulation, 1, 2,
                 {A::LoadSecurity, A::LocalizationQuality}},
                CheckBattery}}}},
    {"Diagnosis", false, 0.f, 2,
     {Stage{2, {{"Go To Device", R::Spawn, P::Displacement, 1, 3,
                 {A::RequestPriority, A::DistanceToGoal, A::BatteryLevel}},
                CheckBattery}},
      Stage{2, {{"Inspect Device", R::Spawn, P::Inspection, 1, 3,
                 {A::DeviceFault, A::LocalizationQuality, A::MapConfidence}},
                CheckBattery}}}},
    {"Cleaning", false, 0.f, 2,
     {Stage{2, {{"Go To Area", R::Spawn, P::Displacement, 1, 2,
                 {A::DistanceToGoal, A::BatteryLevel}},
                CheckBattery}},
      Stage{2, {{"Sweep Cell", R::Spawn, P::Sweeping, 3, 2, {A::DirtLevel, A::ObstacleProximity}},
                CheckBattery}}}},
    {"Surveillance", false, 0.f, 2,
     {Stage{2, {{"Patrol Zone", R::Spawn, P::Displacement, 1, 3,
                 {A::DistanceToGoal, A::IntruderEvidence, A::BatteryLevel}},
                CheckBattery}},
      Stage{2, {{"Watch Zone", R::Spawn, P::Monitoring, 2, 4,
                 {A::IntruderEvidence, A::LocalizationQuality, A::MapConfidence,
                  A::RequestPriority}},
                CheckBattery}}}},
    {"Displacement", false, 0.f, 1,
     {Stage{2, {{"Plan Path", R::Delegate, P::PathPlanning, 1, 3,
                 {A::MapConfidence, A::DistanceToGoal, A::PathClearance}},
                {"Wait For Clearance", R::Monitor, P::Count, 0, 2,
                 {A::PathClearance, A::ObstacleProximity}}}}}},
    {"Path Planning", false, 0.f, 1,
     {Stage{2, {{"Generate New Path", R::Delegate, P::PathPlanning, 1, 6,
                 {A::RefinementGain, A::MapConfidence, A::PathClearance, A::ObstacleProximity,
                  A::DistanceToGoal, A::LocalizationQuality}},
                {"Generate Trajectory", R::Delegate, P::TrajectoryPlanning, 1, 3,
                 {A::PathClearance, A::LocalizationQuality, A::CollisionRisk}}}}}},
    {"Trajectory Planning", false, 0.f, 1,
     {Stage{2, {{"Generate Motor Action", R::Spawn, P::MotorAction, 2, 2,
                 {A::CollisionRisk, A::ObstacleProximity}},
                {"Avoid Obstacle", R::Monitor, P::Count, 0, 5,
                 {A::CollisionRisk, A::ObstacleProximity, A::PathClearance,
                  A::LocalizationQuality, A::MotorLoad}}}}}},
    {"Motor Action", true, 0.25f, 1,
     {Stage{2, {{"Emergency Stop", R::Monitor, P::Count, 0, 1, {A::CollisionRisk}},
                {"Adjust Speed", R::Monitor, P::Count, 0, 2, {A::ObstacleProximity, A::MotorLoad}}}}}},
    {"Manipulation", true, 0.2f, 1,
     {Stage{1, {{"Regrip", R::Monitor, P::Count, 0, 1, {A::LoadSecurity}}}}}},
    {"Inspection", true, 0.15f, 1,
     {Stage{1, {{"Report Fault", R::Monitor, P::Count, 0, 2, {A::DeviceFault, A::MapConfidence}}}}}},
    {"Sweeping", true, 0.2f, 1,
     {Stage{1, {{"Boost Suction", R::Monitor, P::Count, 0, 1, {A::DirtLevel}}}}}},
    {"Monitoring", true, 0.1f, 1,
     {Stage{1, {{"Raise Alarm", R::Monitor, P::Count, 0, 3,
                 {A::IntruderEvidence, A::LocalizationQuality, A::RequestPriority}}}}}},
};

}  // namespace

const Method& method_of(ProblemType type) { return Methods[static_cast<int>(type)]; }
const char* problem_name(ProblemType type) { return Methods[static_cast<int>(type)].problem; }

}  // namespace emo::workload
