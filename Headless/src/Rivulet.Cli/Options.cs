using System;
using System.Collections.Generic;
using System.Globalization;

namespace Rivulet.Cli
{
    /// <summary>"--name value" and "--flag" options, each checked for range; anything left unread is an error.</summary>
    public sealed class Options
    {
        readonly Dictionary<string, string> values = new(StringComparer.Ordinal);
        readonly HashSet<string> flags = new(StringComparer.Ordinal);
        readonly HashSet<string> used = new(StringComparer.Ordinal);

        public Options(string[] args, int start)
        {
            for (int i = start; i < args.Length; i++)
            {
                string arg = args[i];
                if (!arg.StartsWith("--", StringComparison.Ordinal))
                    throw new UsageException($"unexpected '{arg}'; options look like --name value.");
                if (i + 1 < args.Length && !args[i + 1].StartsWith("--", StringComparison.Ordinal))
                    values[arg] = args[++i];
                else
                    flags.Add(arg);
            }
        }

        public string Text(string name, string fallback)
        {
            used.Add(name);
            return values.TryGetValue(name, out string value) ? value : fallback;
        }

        public bool Flag(string name)
        {
            used.Add(name);
            if (values.ContainsKey(name))
                throw new UsageException($"{name} takes no value.");
            return flags.Contains(name);
        }

        public int Int(string name, int fallback, int min, int max)
        {
            string text = Text(name, null);
            if (text == null)
                return fallback;
            if (!int.TryParse(text.Replace("_", ""), NumberStyles.Integer, CultureInfo.InvariantCulture, out int value) || value < min || value > max)
                throw new UsageException($"{name} must be a whole number from {min} to {max} (got '{text}').");
            return value;
        }

        public double Double(string name, double fallback, double min, double max)
        {
            string text = Text(name, null);
            if (text == null)
                return fallback;
            if (!double.TryParse(text, NumberStyles.Float, CultureInfo.InvariantCulture, out double value) || double.IsNaN(value) || value < min || value > max)
                throw new UsageException($"{name} must be a number from {min} to {max} (got '{text}').");
            return value;
        }

        public void ThrowIfUnused()
        {
            foreach (string name in values.Keys)
                if (!used.Contains(name))
                    throw new UsageException($"unknown option '{name}'.");
            foreach (string name in flags)
                if (!used.Contains(name))
                    throw new UsageException($"unknown option '{name}' (or it needs a value).");
        }
    }
}
