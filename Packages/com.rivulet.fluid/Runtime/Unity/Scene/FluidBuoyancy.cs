using System;
using Rivulet.Core.Gpu;
using Rivulet.Gpu;
using Rivulet.Simulation;
using Unity.Collections;
using UnityEngine;
using UnityEngine.Rendering;

namespace Rivulet.Scene
{
    /// <summary>
    /// Two-way coupling: the force and torque the fluid exerts on each obstacle (summed on the GPU over its
    /// boundary particles, pressure and viscosity together, so buoyancy included) reach the colliders'
    /// Rigidbodies. Forces come back with AsyncGPUReadback, a frame or more late, never stalling the GPU; each
    /// arrives as AddForceAtPosition at the obstacle's centre plus AddTorque about it.
    /// </summary>
    [DisallowMultipleComponent]
    [RequireComponent(typeof(FluidBody), typeof(FluidColliders))]
    [AddComponentMenu("Rivulet/Fluid Buoyancy")]
    public sealed class FluidBuoyancy : MonoBehaviour
    {
        [Tooltip("Scales the fluid's forces on bodies (1 = physical).")]
        [Range(0f, 4f)]
        [SerializeField] float strength = 1f;

        FluidBody body;
        FluidColliders colliders;
        Action<AsyncGPUReadbackRequest> onReadback;
        bool pending;
        int generation;
        int requestGeneration;

        void OnEnable()
        {
            body = GetComponent<FluidBody>();
            colliders = GetComponent<FluidColliders>();
            if (body == null || colliders == null)
            {
                // RequireComponent normally guarantees both; if one could not be added, say so once and stay off.
                Debug.LogError($"Rivulet: '{name}' has Fluid Buoyancy without {(body == null ? "a Fluid Body" : "Fluid Colliders")} on the same GameObject; add it, or remove Fluid Buoyancy.", this);
                enabled = false;
                return;
            }
            onReadback = OnReadback;
            colliders.ObstaclesChanged += OnObstaclesChanged;
            if (!SystemInfo.supportsAsyncGPUReadback)
            {
                Debug.LogWarning($"Rivulet: {SystemInfo.graphicsDeviceType} has no AsyncGPUReadback; fluid forces on rigidbodies are off.", this);
                enabled = false;
            }
        }

        void OnDisable()
        {
            if (colliders != null)
                colliders.ObstaclesChanged -= OnObstaclesChanged;
            generation++;   // a readback still in flight is ignored when it lands
        }

        // Obstacle slots changed: forces read before the change may belong to another collider.
        void OnObstaclesChanged(FluidColliders _) => generation++;

        void LateUpdate()
        {
            var solver = body != null ? body.Solver : null;
            if (pending || solver == null || colliders.Obstacles.Count == 0)
                return;
            if (!(solver.ObstacleForces is UnityGpuBuffer forces) || forces.Buffer == null)
                return;
            pending = true;
            requestGeneration = generation;
            AsyncGPUReadback.Request(forces.Buffer, onReadback);
        }

        void OnReadback(AsyncGPUReadbackRequest request)
        {
            pending = false;
            if (request.hasError || requestGeneration != generation || !isActiveAndEnabled)
                return;
            NativeArray<ObstacleForce> forces = request.GetData<ObstacleForce>();
            var obstacles = colliders.Obstacles;
            for (int i = 0; i < obstacles.Count; i++)
            {
                FluidColliders.Tracked entry = obstacles[i];
                Rigidbody rb = entry.Body;
                if (rb == null || rb.isKinematic || entry.Collider == null || entry.Handle >= forces.Length)
                    continue;
                ObstacleForce f = forces[entry.Handle];
                Vector3 force = f.Force.ToUnity() * strength;
                Vector3 torque = f.Torque.ToUnity() * strength;
                if (!IsFinite(force) || !IsFinite(torque))
                    continue;
                rb.AddForceAtPosition(force, ColliderShapes.WorldCentre(entry.Collider), ForceMode.Force);
                rb.AddTorque(torque, ForceMode.Force);
            }
        }

        static bool IsFinite(Vector3 v) => float.IsFinite(v.x) && float.IsFinite(v.y) && float.IsFinite(v.z);
    }
}
