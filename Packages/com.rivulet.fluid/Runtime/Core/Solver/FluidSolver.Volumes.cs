using System.Numerics;
using Rivulet.Core.Detection;
using Rivulet.Core.Emission;
using Rivulet.Core.Fields;
using Rivulet.Core.Geometry;

namespace Rivulet.Core.Solver
{
    /// <summary>
    /// The solver's gameplay volumes, each in fixed slots handed out by handle (allocation-free to move or retune
    /// every frame): force fields, detectors, sinks and emitters (nozzles, and one-shot bursts).
    /// </summary>
    public sealed partial class FluidSolver
    {
        /// <summary>Adds a force field, acting from the next substep; returns its handle. Throws when it is invalid or every slot is used.</summary>
        public int AddForceField(in ForceField field) => Live().forceFields.Add(field);

        /// <summary>Replaces a field (moved, retuned); allocates nothing, so components may call it every frame.</summary>
        public void SetForceField(int handle, in ForceField field) => Live().forceFields.Set(handle, field);

        public void RemoveForceField(int handle) => Live().forceFields.Remove(handle);

        /// <summary>Adds a detector: each frame <see cref="Advance"/> counts the fluid inside it, read by <see cref="ReadDetector"/> a frame or more later.</summary>
        public int AddDetector(in Region volume) => Live().detectors.Add(volume);

        /// <summary>Detectors in use, and how many may be (<see cref="FluidScene.MaxDetectors"/>).</summary>
        public (int Active, int Capacity) Detectors => (detectors.Count, detectors.Capacity);

        public void SetDetector(int handle, in Region volume) => Live().detectors.Set(handle, volume);

        public void RemoveDetector(int handle) => Live().detectors.Remove(handle);

        /// <summary>The latest count that arrived for a detector (never waits; <see cref="DetectorReading.Valid"/> is false until the first).</summary>
        public DetectorReading ReadDetector(int handle) => Live().detectors.Read(handle);

        /// <summary>Force fields in use, and how many may be (<see cref="FluidScene.MaxForceFields"/>).</summary>
        public (int Active, int Capacity) ForceFields => (forceFields.Count, forceFields.Capacity);

        /// <summary>Adds a sink: the fluid entering it is removed at the start of every substep. Throws when it is invalid or every slot is used.</summary>
        public int AddSink(in Region region) => Live().sinks.Add(region);

        public void SetSink(int handle, in Region region) => Live().sinks.Set(handle, region);

        public void RemoveSink(int handle) => Live().sinks.Remove(handle);

        /// <summary>Sinks in use, and how many may be (<see cref="FluidScene.MaxSinks"/>).</summary>
        public (int Active, int Capacity) Sinks => (sinks.Count, sinks.Capacity);

        /// <summary>Adds a nozzle that emits from the next substep on (into free slots: see <see cref="FluidScene.Capacity"/>). Throws when it is invalid or every slot is used.</summary>
        public int AddEmitter(in Nozzle nozzle) => Live().emitters.Add(nozzle);

        /// <summary>Replaces a nozzle (moved, retuned); its jet keeps the distance it travelled since its last layer.</summary>
        public void SetEmitter(int handle, in Nozzle nozzle) => Live().emitters.Set(handle, nozzle);

        public void RemoveEmitter(int handle) => Live().emitters.Remove(handle);

        /// <summary>Emitters in use, and how many may be (<see cref="FluidScene.MaxEmitters"/>).</summary>
        public (int Active, int Capacity) Emitters => (emitters.Count, emitters.Capacity);

        /// <summary>Fills <paramref name="region"/> with fluid at the rest spacing moving at <paramref name="velocity"/>, at the next substep, wherever it is free; returns the lattice points tried.</summary>
        public int EmitBurst(in Region region, Vector3 velocity) => Live().emitters.Burst(region, velocity);
    }
}
