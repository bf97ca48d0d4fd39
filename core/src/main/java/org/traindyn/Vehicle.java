package org.traindyn;

import java.util.Objects;
import org.traindyn.physics.PhysicalRange;
import org.traindyn.physics.VehicleResistance;
import org.traindyn.units.Speed;

/**
 * One vehicle of a train: a traction unit (locomotive, multiple unit) or a hauled vehicle (coach,
 * wagon), with its masses, rotating-mass coefficient, length, optional own speed limit and optional
 * own running resistance. Immutable; build with {@link #tractionUnit(String)} or {@link #hauled(String)}.
 * Every value must lie in its {@link PhysicalRange}.
 */
public final class Vehicle {

    private final String name;
    private final boolean tractionUnit;
    private final double emptyMassKg;
    private final double loadKg;
    private final double rotatingMassFactor;
    private final double lengthM;
    private final Speed maxSpeed;
    private final VehicleResistance resistance;

    private Vehicle(Builder b) {
        this.name = b.name;
        this.tractionUnit = b.tractionUnit;
        String f = "vehicle '" + b.name + "' ";
        this.emptyMassKg = PhysicalRange.VEHICLE_MASS_KG.check(f + "mass (kg)", b.emptyMassKg);
        this.loadKg = PhysicalRange.LOAD_KG.check(f + "load (kg)", b.loadKg);
        this.rotatingMassFactor = PhysicalRange.ROTATING_MASS_FACTOR.check(f + "rotating mass factor",
                b.rotatingMassFactor);
        this.lengthM = PhysicalRange.LENGTH_M.check(f + "length (m)", b.lengthM);
        this.maxSpeed = b.maxSpeed;
        if (maxSpeed != null) {
            PhysicalRange.SPEED_LIMIT_KMH.check(f + "max speed (km/h)", maxSpeed.toKmh());
        }
        this.resistance = b.resistance;
    }

    /**
     * Starts a traction unit (rotating-mass factor 1.09 unless set).
     *
     * @param name a name for messages and output
     * @return a builder
     */
    public static Builder tractionUnit(String name) {
        return new Builder(name, true, 1.09);
    }

    /**
     * Starts a hauled vehicle (rotating-mass factor 1.06 unless set).
     *
     * @param name a name for messages and output
     * @return a builder
     */
    public static Builder hauled(String name) {
        return new Builder(name, false, 1.06);
    }

    /** @return the vehicle's name */
    public String name() {
        return name;
    }

    /** @return true for a locomotive or multiple unit */
    public boolean isTractionUnit() {
        return tractionUnit;
    }

    /** @return empty mass, kg */
    public double emptyMassKg() {
        return emptyMassKg;
    }

    /** @return load carried, kg */
    public double loadKg() {
        return loadKg;
    }

    /** @return mass with load, kg */
    public double totalMassKg() {
        return emptyMassKg + loadKg;
    }

    /** @return rotating-mass coefficient ρ, ≥ 1 */
    public double rotatingMassFactor() {
        return rotatingMassFactor;
    }

    /** @return length over buffers, m */
    public double lengthM() {
        return lengthM;
    }

    /** @return the vehicle's own speed limit, or null if it has none */
    public Speed maxSpeed() {
        return maxSpeed;
    }

    /** @return the vehicle's own running resistance, or null if the train gives one for all */
    public VehicleResistance resistance() {
        return resistance;
    }

    @Override
    public String toString() {
        return (tractionUnit ? "traction unit " : "vehicle ") + name;
    }

    /** Collects a vehicle's data; every setter names its unit. */
    public static final class Builder {
        private final String name;
        private final boolean tractionUnit;
        private double emptyMassKg = Double.NaN;
        private double loadKg;
        private double rotatingMassFactor;
        private double lengthM = Double.NaN;
        private Speed maxSpeed;
        private VehicleResistance resistance;

        private Builder(String name, boolean tractionUnit, double rotatingMassFactor) {
            this.name = Objects.requireNonNull(name, "vehicle name");
            this.tractionUnit = tractionUnit;
            this.rotatingMassFactor = rotatingMassFactor;
        }

        /**
         * @param kg empty mass, kg
         * @return this builder
         */
        public Builder massKg(double kg) {
            this.emptyMassKg = kg;
            return this;
        }

        /**
         * @param tonnes empty mass, t
         * @return this builder
         */
        public Builder massTonnes(double tonnes) {
            return massKg(tonnes * 1000.0);
        }

        /**
         * @param kg load carried, kg
         * @return this builder
         */
        public Builder loadKg(double kg) {
            this.loadKg = kg;
            return this;
        }

        /**
         * @param tonnes load carried, t
         * @return this builder
         */
        public Builder loadTonnes(double tonnes) {
            return loadKg(tonnes * 1000.0);
        }

        /**
         * @param rho rotating-mass coefficient, ≥ 1
         * @return this builder
         */
        public Builder rotatingMassFactor(double rho) {
            this.rotatingMassFactor = rho;
            return this;
        }

        /**
         * @param metres length over buffers, m
         * @return this builder
         */
        public Builder lengthM(double metres) {
            this.lengthM = metres;
            return this;
        }

        /**
         * @param speed the vehicle's speed limit
         * @return this builder
         */
        public Builder maxSpeed(Speed speed) {
            this.maxSpeed = speed;
            return this;
        }

        /**
         * @param vehicleResistance the vehicle's own running resistance
         * @return this builder
         */
        public Builder resistance(VehicleResistance vehicleResistance) {
            this.resistance = vehicleResistance;
            return this;
        }

        /** @return the vehicle, validated */
        public Vehicle build() {
            return new Vehicle(this);
        }
    }
}
