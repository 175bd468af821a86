using System;
using System.Collections.Generic;

namespace Rivulet.Core.Solver
{
    /// <summary>The simulation cannot be set up as asked; the message lists every problem and how to fix it.</summary>
    public sealed class FluidConfigurationException : Exception
    {
        public FluidConfigurationException(IReadOnlyList<string> problems)
            : base("The fluid cannot be simulated as configured:\n- " + string.Join("\n- ", problems))
        {
            Problems = problems;
        }

        public IReadOnlyList<string> Problems { get; }
    }
}
