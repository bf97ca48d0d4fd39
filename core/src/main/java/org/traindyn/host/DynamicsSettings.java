package org.traindyn.host;

import java.util.function.Supplier;
import org.traindyn.physics.Checks;
import org.traindyn.physics.CurveResistanceFormula;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.RocklCurveResistance;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.RungeKutta4Integrator;

/**
 * The settings of a dynamics engine: the curve formula, the mass model, the integrator and the longest integration
 * step. Immutable; {@code withX} gives a copy with one setting changed.
 */
final class DynamicsSettings {

    /** Röckl's standard gauge, point mass, RK4, steps of at most 1 s. */
    static final DynamicsSettings DEFAULTS = new DynamicsSettings(RocklCurveResistance.standardGauge(),
            MassModel.POINT_MASS, RungeKutta4Integrator::new, 1.0, false, Double.NaN, Double.NaN);

    private final CurveResistanceFormula curveFormula;
    private final MassModel massModel;
    private final Supplier<MotionIntegrator> integratorFactory;
    private final double maxStepS;
    private final boolean closedForm;
    private final double followerReleaseMarginMps;
    private final double followingHorizonS;

    private DynamicsSettings(CurveResistanceFormula curveFormula, MassModel massModel,
                             Supplier<MotionIntegrator> integratorFactory, double maxStepS, boolean closedForm,
                             double followerReleaseMarginMps, double followingHorizonS) {
        this.curveFormula = curveFormula;
        this.massModel = massModel;
        this.integratorFactory = integratorFactory;
        this.maxStepS = maxStepS;
        this.closedForm = closedForm;
        this.followerReleaseMarginMps = followerReleaseMarginMps;
        this.followingHorizonS = followingHorizonS;
    }

    /**
     * @return true if trains are planned in closed form: each piece to its natural end (a corner of the tractive
     *     effort, a limit, a breakpoint, a braking point), run exactly by hosts that can, and left alone until it ends
     *     or what it depends on changes
     */
    boolean closedForm() {
        return closedForm;
    }

    DynamicsSettings withClosedForm(boolean on) {
        return new DynamicsSettings(curveFormula, massModel, integratorFactory, maxStepS, on, followerReleaseMarginMps,
                followingHorizonS);
    }

    /**
     * @return the driving rule of a follower on moving block in closed form: how far the speed its braking curve
     *     permits at its position must exceed its own before a braking piece it keeps is given up and the train
     *     planned again, m/s; NaN when the rule is off (a follower is planned again at every growth of its authority)
     */
    double followerReleaseMarginMps() {
        return followerReleaseMarginMps;
    }

    DynamicsSettings withFollowerReleaseMarginMps(double marginMps) {
        if (!Double.isNaN(marginMps)) {
            Checks.notNegative("follower release margin (m/s)", marginMps);
        }
        return new DynamicsSettings(curveFormula, massModel, integratorFactory, maxStepS, closedForm, marginMps,
                followingHorizonS);
    }

    /**
     * @return how far ahead a follower on moving block in closed form is planned against the motion of the train
     *     ahead, s; NaN when followers are planned against the rear as it is (see
     *     {@code DynamicsEngine#setFollowingHorizonS})
     */
    double followingHorizonS() {
        return followingHorizonS;
    }

    DynamicsSettings withFollowingHorizonS(double seconds) {
        if (!Double.isNaN(seconds)) {
            Checks.positive("following horizon (s)", seconds);
        }
        return new DynamicsSettings(curveFormula, massModel, integratorFactory, maxStepS, closedForm,
                followerReleaseMarginMps, seconds);
    }

    /** @return curve resistance as a function of radius */
    CurveResistanceFormula curveFormula() {
        return curveFormula;
    }

    /** @return point mass at the head, or homogeneous strip */
    MassModel massModel() {
        return massModel;
    }

    /** @return makes the integrator the driver steps with */
    Supplier<MotionIntegrator> integratorFactory() {
        return integratorFactory;
    }

    /** @return the longest integration step inside a calculation period, s */
    double maxStepS() {
        return maxStepS;
    }

    DynamicsSettings withCurveFormula(CurveResistanceFormula formula) {
        return new DynamicsSettings(Checks.notNull("curve formula", formula), massModel, integratorFactory, maxStepS,
                closedForm, followerReleaseMarginMps, followingHorizonS);
    }

    DynamicsSettings withMassModel(MassModel model) {
        return new DynamicsSettings(curveFormula, Checks.notNull("mass model", model), integratorFactory, maxStepS,
                closedForm, followerReleaseMarginMps, followingHorizonS);
    }

    DynamicsSettings withIntegrator(Supplier<MotionIntegrator> factory) {
        return new DynamicsSettings(curveFormula, massModel, Checks.notNull("integrator", factory), maxStepS,
                closedForm, followerReleaseMarginMps, followingHorizonS);
    }

    DynamicsSettings withMaxStepS(double seconds) {
        return new DynamicsSettings(curveFormula, massModel, integratorFactory,
                Checks.positive("max step (s)", seconds), closedForm, followerReleaseMarginMps, followingHorizonS);
    }
}
