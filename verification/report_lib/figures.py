"""Figures the test binaries record (tests/figures.hpp, read through --gtest_output=json): the 2-D
reference's self-checks, the kernel's onset-phase errors, the wall as a particle, and the momentum
cloud (docs/verification.md "The 2-D reference", "The onset phase", "Momentum")."""


def _pick(figures, suite, names):
    return {name: figures[f"{suite}.{name}"] for name in names}


def reference_2d(tools):
    f = tools.test_figures("test_reference_2d")
    return _pick(f, "Reference2d", ["ReproducesThePublic2dCases", "ReproducesItsGeneratedCases",
                                    "IsThe1dSolutionWhereTheNormalStaysFixed",
                                    "WithTheTurningSwitchedOffIsThe1dSolution", "EnergyBudgetCloses",
                                    "MovingNearlyFlatWallIsAWallAtRestSeenFromAMovingFrame",
                                    "FrictionlessElasticObliqueContactKeepsItsSpeeds"])


def kernel_2d(tools):
    f = tools.test_figures("test_collisions_2d")
    onset = f["Kernel2d.OnsetPhaseErrorOfTheSpringIsSecondOrder"]
    cases = sorted({k.split(".")[0] for k in onset}, key=list(k.split(".")[0] for k in onset).index)
    return {"onset_phase": {c: {"e_t_error_tc200": onset[f"{c}.e_t_error_tc200"],
                                "e_t_error_tc400": onset[f"{c}.e_t_error_tc400"], "order": onset[f"{c}.order"]}
                            for c in cases},
            "wall_as_particle": f["Kernel2d.TheWallAsAParticleScalesTheContactAsHertzSays"]}


def momentum(tools):
    f = tools.test_figures("test_momentum")
    return {"cloud": f["MomentumCloud.ManyCollisionsHappen"],
            "linear": f["MomentumCloud.LinearMomentumIsKeptToRoundOff"],
            "angular_radius_arm": f["MomentumCloud.AngularMomentumChangesByTheUnbalancedLeverArmTorque"],
            "angular_contact_point_arm": f["MomentumCloud.AngularMomentumIsKeptToRoundOffWithTheContactPointArm"]}
