using System;
using System.Runtime.InteropServices;
using System.Threading;

namespace Rivulet.Cli.Run
{
    /// <summary>
    /// Turns Ctrl-C, SIGTERM and SIGHUP into a request the command sees at its next safe point (the end of a frame),
    /// so it can remove what it half wrote and exit with 128 + the signal's number (130, 143, 129) instead of dying
    /// mid-write. Registered for the life of one command.
    /// </summary>
    public sealed class Interruption : IDisposable
    {
        readonly PosixSignalRegistration[] registrations;
        int signal;

        public Interruption()
        {
            registrations = new[]
            {
                PosixSignalRegistration.Create(PosixSignal.SIGINT, Request),
                PosixSignalRegistration.Create(PosixSignal.SIGTERM, Request),
                PosixSignalRegistration.Create(PosixSignal.SIGHUP, Request),
            };
        }

        public bool Requested => Volatile.Read(ref signal) != 0;

        /// <summary>Throws <see cref="InterruptedException"/> once a signal has arrived.</summary>
        public void ThrowIfRequested()
        {
            int received = Volatile.Read(ref signal);
            if (received != 0)
                throw new InterruptedException((PosixSignal)received);
        }

        void Request(PosixSignalContext context)
        {
            context.Cancel = true;
            Interlocked.CompareExchange(ref signal, (int)context.Signal, 0);
        }

        public void Dispose()
        {
            foreach (PosixSignalRegistration registration in registrations)
                registration.Dispose();
        }
    }

    /// <summary>A command stopped by a signal; <see cref="ExitCode"/> is 128 + the signal's number, as shells report.</summary>
    public sealed class InterruptedException : Exception
    {
        public InterruptedException(PosixSignal signal)
            : base($"stopped by {Name(signal)}")
        {
            ExitCode = 128 + Number(signal);
        }

        public int ExitCode { get; }

        static string Name(PosixSignal signal) => signal switch
        {
            PosixSignal.SIGINT => "SIGINT (Ctrl-C)",
            PosixSignal.SIGTERM => "SIGTERM",
            PosixSignal.SIGHUP => "SIGHUP",
            _ => signal.ToString(),
        };

        static int Number(PosixSignal signal) => signal switch
        {
            PosixSignal.SIGHUP => 1,
            PosixSignal.SIGINT => 2,
            PosixSignal.SIGTERM => 15,
            _ => 1,
        };
    }
}
