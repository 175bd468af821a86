namespace Rivulet.Shaders
{
    public enum LintSeverity
    {
        Warning,
        Error,
    }

    /// <summary>One thing Unity's FXC or a mobile GPU would reject (or handle badly) that glslang accepted.</summary>
    public sealed record LintFinding(LintSeverity Severity, string Rule, string File, string Kernel, int Line, string Message)
    {
        public override string ToString() =>
            $"{File}({Line}): {(Severity == LintSeverity.Error ? "error" : "warning")} [{Rule}] kernel {Kernel}: {Message}";
    }
}
