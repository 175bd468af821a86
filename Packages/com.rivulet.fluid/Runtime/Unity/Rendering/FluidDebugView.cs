using System.Collections.Generic;
using Rivulet.Core.Gpu;
using Rivulet.Core.Rendering;
using Rivulet.Simulation;
using UnityEngine;
using UnityEngine.Rendering;

namespace Rivulet.Rendering
{
    /// <summary>
    /// Debug views that work in player builds: the simulation bounds, the initial fluid box and the hash grid's
    /// floor as lines (the seed's DrawLines), and fluid or boundary particles as lit spheres (ray-traced sprites
    /// writing depth, fluid coloured by speed). Drawn with Rivulet's own matrices, so nothing depends on a
    /// pipeline's shader library: from a per-camera command buffer after opaque geometry in the Built-in RP, after
    /// each camera renders under a scriptable pipeline (URP).
    /// </summary>
    [AddComponentMenu("Rivulet/Fluid Debug View")]
    public sealed class FluidDebugView : MonoBehaviour
    {
        static readonly int WorldToViewId = Shader.PropertyToID("_FluidWorldToView");
        static readonly int ViewToClipId = Shader.PropertyToID("_FluidViewToClip");
        static readonly int OrthographicId = Shader.PropertyToID("_FluidOrthographic");
        static readonly int ParticleCountId = Shader.PropertyToID("_FluidParticleCount");
        static readonly int SpriteRadiusId = Shader.PropertyToID("_FluidSpriteRadius");
        static readonly int ParticlesId = Shader.PropertyToID("_FluidParticles");
        static readonly int BoundaryId = Shader.PropertyToID("_FluidBoundaryParticles");
        static readonly int LinesId = Shader.PropertyToID("_FluidDebugLines");
        static readonly int LightId = Shader.PropertyToID("_FluidLightDirection");
        static readonly int SpeedScaleId = Shader.PropertyToID("_FluidSpeedScale");
        const int SpheresPass = 0, LinesPass = 1;
        const string BoundaryKeyword = "FLUID_BOUNDARY_PARTICLES";

        [SerializeField] FluidBody fluid = null;

        [Tooltip("Hidden/Rivulet/Fluid Debug (wired in the prefab).")]
        [SerializeField] Shader debugShader = null;

        [SerializeField] Light mainLight = null;

        [SerializeField] bool showBounds = true;
        [SerializeField] bool showInitialFluid = true;
        [SerializeField] bool showGrid = false;
        [SerializeField] bool showFluidParticles = true;
        [SerializeField] bool showBoundaryParticles = false;

        [Tooltip("Speed (m/s) drawn white.")]
        [Min(0.01f)]
        [SerializeField] float speedScale = 2f;

        readonly List<DebugLineVertex> lineVertices = new List<DebugLineVertex>();
        CameraCommandBuffers cameraBuffers;
        EndOfCameraCommands pipelineCommands;
        Material fluidMaterial, boundaryMaterial;
        GraphicsBuffer lines;
        int lineCount;

        void OnEnable()
        {
            if (fluid == null || debugShader == null || !debugShader.isSupported)
            {
                Debug.LogError($"Rivulet: Fluid Debug View '{name}' needs a Fluid Body and the 'Hidden/Rivulet/Fluid Debug' shader (supported on {SystemInfo.graphicsDeviceType}).", this);
                enabled = false;
                return;
            }
            fluidMaterial = new Material(debugShader) { name = "Rivulet Debug (fluid)", hideFlags = HideFlags.HideAndDontSave };
            boundaryMaterial = new Material(debugShader) { name = "Rivulet Debug (boundary)", hideFlags = HideFlags.HideAndDontSave };
            boundaryMaterial.EnableKeyword(BoundaryKeyword);
            fluid.SolverCreated += OnSolverCreated;
            fluid.SolverReleasing += OnSolverReleasing;
            if (fluid.Solver != null)
                OnSolverCreated(fluid);
            if (GraphicsSettings.currentRenderPipeline == null)
            {
                cameraBuffers = new CameraCommandBuffers("Rivulet Fluid Debug", CameraEvent.AfterForwardOpaque, Record);
            }
            else
            {
                // Scriptable pipelines: after each camera renders, like EndOfCameraSurface.
                pipelineCommands = new EndOfCameraCommands("Rivulet Fluid Debug (end of camera)", RecordAfterCamera);
            }
        }

        void OnDisable()
        {
            cameraBuffers?.Dispose();
            cameraBuffers = null;
            pipelineCommands?.Dispose();
            pipelineCommands = null;
            if (fluid != null)
            {
                fluid.SolverCreated -= OnSolverCreated;
                fluid.SolverReleasing -= OnSolverReleasing;
            }
            OnSolverReleasing(fluid);
            UnityObjects.Release(fluidMaterial);
            UnityObjects.Release(boundaryMaterial);
            fluidMaterial = boundaryMaterial = null;
        }

        void OnSolverCreated(FluidBody body)
        {
            lineVertices.Clear();
            if (showBounds)
                DebugLines.AddBox(lineVertices, body.Solver.Container, DebugLines.BoundsColour);
            if (showInitialFluid)
                DebugLines.AddBox(lineVertices, body.InitialFluidBounds, DebugLines.FluidColour);
            if (showGrid)
                DebugLines.AddGridFloor(lineVertices, body.Solver.Grid, DebugLines.GridColour);
            lines?.Release();
            lines = null;
            lineCount = lineVertices.Count;
            if (lineCount == 0)
                return;
            lines = new GraphicsBuffer(GraphicsBuffer.Target.Structured, lineCount, DebugLineVertex.Stride) { name = "Rivulet.DebugLines" };
            lines.SetData(lineVertices);
        }

        void OnSolverReleasing(FluidBody body)
        {
            lines?.Release();
            lines = null;
            lineCount = 0;
        }

        void RecordAfterCamera(Camera camera, CommandBuffer cmd)
        {
            cmd.SetRenderTarget(BuiltinRenderTextureType.CameraTarget);
            Record(camera, cmd);
        }

        void Record(Camera camera, CommandBuffer cmd)
        {
            var solver = fluid.Solver;
            if (solver == null)
                return;
            cmd.SetGlobalMatrix(WorldToViewId, camera.worldToCameraMatrix);
            cmd.SetGlobalMatrix(ViewToClipId, GL.GetGPUProjectionMatrix(camera.projectionMatrix, true));
            cmd.SetGlobalFloat(OrthographicId, camera.orthographic ? 1f : 0f);
            cmd.SetGlobalFloat(SpriteRadiusId, solver.ParticleRadius);
            cmd.SetGlobalFloat(SpeedScaleId, speedScale);
            Vector3 light = mainLight != null ? -mainLight.transform.forward : Vector3.up;
            cmd.SetGlobalVector(LightId, camera.worldToCameraMatrix.MultiplyVector(light).normalized);
            if (showFluidParticles && fluid.RenderParticles != null)
            {
                cmd.SetGlobalBuffer(ParticlesId, fluid.RenderParticles);
                cmd.SetGlobalFloat(ParticleCountId, fluid.ParticleCount);
                cmd.DrawProcedural(Matrix4x4.identity, fluidMaterial, SpheresPass, MeshTopology.Triangles, fluid.ParticleCount * 6, 1, null);
            }
            if (showBoundaryParticles && solver.Boundary is Gpu.UnityGpuBuffer boundary && boundary.Buffer != null)
            {
                int count = solver.StaticBoundaryCount + solver.Obstacles.SampleCount;
                cmd.SetGlobalBuffer(BoundaryId, boundary.Buffer);
                cmd.SetGlobalFloat(ParticleCountId, count);
                cmd.DrawProcedural(Matrix4x4.identity, boundaryMaterial, SpheresPass, MeshTopology.Triangles, count * 6, 1, null);
            }
            if (lines != null)
            {
                cmd.SetGlobalBuffer(LinesId, lines);
                cmd.DrawProcedural(Matrix4x4.identity, fluidMaterial, LinesPass, MeshTopology.Lines, lineCount, 1, null);
            }
        }
    }
}
