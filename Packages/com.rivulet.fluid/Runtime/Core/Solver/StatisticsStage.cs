using Rivulet.Core.Gpu;

namespace Rivulet.Core.Solver
{
    /// <summary>
    /// The statistics counters (Statistics.hlsl): collected per substep by Diagnostics.compute (neighbour-list
    /// overflow and the largest list, escapes and NaN resets, whose particle flags it clears) and by the scheme's
    /// kernels; copied to the CPU asynchronously once a frame, each copy followed in the GPU's order by a kernel that
    /// clears them, so no count is lost or counted twice and nothing waits.
    /// </summary>
    sealed class StatisticsStage : System.IDisposable
    {
        readonly SolverContext context;
        readonly SolverIds ids;
        readonly IComputeProgram program;
        readonly int collectKernel, clearKernel, populationId;
        readonly IGpuReadback readback;
        readonly uint[] arrived = new uint[SolverStatistics.Slots];
        readonly uint[] blocking = new uint[SolverStatistics.Slots];
        SolverStatistics unread;
        long polledArrivals;

        public StatisticsStage(SolverContext context)
        {
            this.context = context;
            ids = context.Ids;
            program = context.Gpu.LoadComputeProgram("Diagnostics");
            collectKernel = program.FindKernel("CollectStatistics");
            clearKernel = program.FindKernel("ClearStatistics");
            populationId = context.Gpu.PropertyToId("_Population");
            program.SetInt(ids.ParticleCount, context.ParticleCount);
            context.Neighbours.ApplyLayout(program);
            readback = context.Gpu.CreateReadback(context.Statistics);
            Clear();
        }

        /// <summary>The counters of the last copy that arrived (covering <see cref="SolverStatistics.Steps"/> substeps).</summary>
        public SolverStatistics Latest { get; private set; }

        /// <summary>Copies that arrived so far.</summary>
        public long Arrivals { get; private set; }

        /// <summary>Counts the step that left its state in <see cref="SolverContext.Current"/>.</summary>
        public void Collect()
        {
            program.SetBuffer(collectKernel, ids.Particles, context.Current);
            program.SetBuffer(collectKernel, ids.Neighbours, context.Neighbours.Lists);
            program.SetBuffer(collectKernel, ids.Statistics, context.Statistics);
            program.SetBuffer(collectKernel, populationId, context.Grid.Population);
            context.DispatchLive(program, collectKernel);
        }

        /// <summary>Queues a copy of the counters and their clearing behind it, unless the last copy has not arrived yet.</summary>
        public void RequestCopy()
        {
            if (readback.Request())
                Clear();
        }

        /// <summary>Takes in a copy that arrived; true when <see cref="Latest"/> changed since the last poll (here or in <see cref="ReadAndReset"/>).</summary>
        public bool Poll()
        {
            if (readback.TryRead(arrived))
                Arrive();
            bool changed = Arrivals != polledArrivals;
            polledArrivals = Arrivals;
            return changed;
        }

        /// <summary>Waits for the copy on its way, if one is, so that the next <see cref="Poll"/> takes it in (a stall: saving a state).</summary>
        public void Settle()
        {
            if (readback.WaitAndRead(arrived))
                Arrive();
        }

        void Arrive()
        {
            Latest = SolverStatistics.From(arrived);
            unread.Accumulate(Latest);
            Arrivals++;
        }

        /// <summary>
        /// Everything counted since the last call, now: the copies that arrived meanwhile, the one still on its way
        /// (waited for) and the counters since it. A stall, for tests and tools.
        /// </summary>
        public SolverStatistics ReadAndReset()
        {
            if (readback.WaitAndRead(arrived))
                Arrive();
            context.Statistics.GetData(blocking, 0, 0, SolverStatistics.Slots);
            Clear();
            SolverStatistics total = unread;
            total.Accumulate(SolverStatistics.From(blocking));
            unread = default;
            return total;
        }

        void Clear()
        {
            program.SetBuffer(clearKernel, ids.Statistics, context.Statistics);
            program.Dispatch(clearKernel, 1, 1, 1);
        }

        public void Dispose() => readback.Dispose();
    }
}
