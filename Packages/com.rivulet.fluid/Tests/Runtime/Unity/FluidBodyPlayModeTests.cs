using System.Collections;
using NUnit.Framework;
using Rivulet.Core.Gpu;
using Rivulet.Simulation;
using UnityEngine;
using UnityEngine.Profiling;
using UnityEngine.TestTools;
#if UNITY_EDITOR
using UnityEditor;
#endif

namespace Rivulet.Tests
{
    /// <summary>
    /// PlayMode: the package's prefab in a scene runs 60 frames without NaN, keeps every particle inside its
    /// bounds, allocates nothing managed per frame once running (the profiler's GC.Alloc recorder), and releases
    /// its GPU memory when disabled. Needs a device with compute shaders.
    /// </summary>
    public sealed class FluidBodyPlayModeTests
    {
        const string PrefabPath = "Packages/com.rivulet.fluid/Prefabs/Fluid Body.prefab";

        [UnityTest]
        public IEnumerator ThePrefabRunsSixtyFramesCleanly()
        {
            if (!SystemInfo.supportsComputeShaders)
            {
                Assert.Ignore("This device has no compute shaders.");
                yield break;
            }
            GameObject prefab = null;
#if UNITY_EDITOR
            prefab = AssetDatabase.LoadAssetAtPath<GameObject>(PrefabPath);
#endif
            if (prefab == null)
            {
                Assert.Ignore("The prefab loads through the AssetDatabase; run this test in the Editor.");
                yield break;
            }
            GameObject instance = Object.Instantiate(prefab);
            var body = instance.GetComponent<FluidBody>();
            try
            {
                for (int i = 0; i < 30; i++)
                    yield return null;
                Assert.That(body.Problem, Is.Null);
                Assert.That(body.Solver, Is.Not.Null);

                Recorder allocations = Recorder.Get("GC.Alloc");
                allocations.FilterToCurrentThread();
                allocations.enabled = true;
                int frames = 0, allocatingFrames = 0;
                for (int i = 0; i < 30; i++)
                {
                    yield return null;
                    frames++;
                    if (allocations.sampleBlockCount > 0)
                        allocatingFrames++;
                }
                allocations.enabled = false;
                Assert.That(allocatingFrames, Is.Zero, $"frames with GC.Alloc samples out of {frames}");

                var particles = new FluidParticle[body.Solver.ParticleCount];
                body.Solver.ReadParticles(particles);
                var box = body.Solver.Container;
                foreach (FluidParticle p in particles)
                {
                    Assert.That(float.IsFinite(p.Position.X) && float.IsFinite(p.Position.Y) && float.IsFinite(p.Position.Z), Is.True, "finite position");
                    Assert.That(box.Expand(1e-4f).Contains(p.Position), Is.True, $"{p.Position} inside {box}");
                }

                body.enabled = false;
                Assert.That(body.Solver, Is.Null);
                // Counted before the device is disposed (it would free leftovers itself, and GpuMemoryBytes reads 0
                // once it is gone, whatever happened).
                Assert.That(body.BuffersLeftAtRelease, Is.Zero, "buffers still in the device after the solver and the render copy were released");
            }
            finally
            {
                Object.Destroy(instance);
            }
        }
    }
}
