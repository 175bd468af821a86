using System;
using System.IO;

namespace Rivulet.Cli.Run
{
    /// <summary>
    /// A command's output folder assembled beside its destination (<c>DIR.partial-PID</c>) and moved into place only
    /// when complete: a failed or interrupted command removes its staging folder and leaves any previous result as
    /// it was. Dispose without <see cref="Commit"/> abandons the staging folder.
    /// </summary>
    public sealed class StagedOutput : IDisposable
    {
        bool committed;

        StagedOutput(string destination, string staging)
        {
            Destination = destination;
            Folder = staging;
        }

        /// <summary>Where the finished output goes.</summary>
        public string Destination { get; }

        /// <summary>Where the command writes meanwhile.</summary>
        public string Folder { get; }

        /// <summary>Checks the destination's parent is writable and makes a fresh staging folder with <paramref name="subfolders"/>.</summary>
        public static StagedOutput Prepare(string destination, params string[] subfolders)
        {
            string parent = Path.GetDirectoryName(destination) ?? ".";
            string staging = destination + ".partial-" + Environment.ProcessId;
            try
            {
                Directory.CreateDirectory(parent);
                if (Directory.Exists(staging))
                    Directory.Delete(staging, true);
                Directory.CreateDirectory(staging);
                foreach (string subfolder in subfolders)
                    Directory.CreateDirectory(Path.Combine(staging, subfolder));
                File.WriteAllText(Path.Combine(staging, ".probe"), "");
                File.Delete(Path.Combine(staging, ".probe"));
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                TryDelete(staging);
                throw new UsageException($"cannot write to '{destination}' ({e.Message}); choose a writable folder with --out.");
            }
            return new StagedOutput(destination, staging);
        }

        /// <summary>Replaces the destination with the finished staging folder.</summary>
        public void Commit()
        {
            if (Directory.Exists(Destination))
                Directory.Delete(Destination, true);
            Directory.Move(Folder, Destination);
            committed = true;
        }

        public void Dispose()
        {
            if (!committed)
                TryDelete(Folder);
        }

        static void TryDelete(string folder)
        {
            try
            {
                if (Directory.Exists(folder))
                    Directory.Delete(folder, true);
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                Console.Error.WriteLine($"rivulet: could not remove '{folder}' ({e.Message}); delete it by hand.");
            }
        }
    }
}
