using System;
using EgoMDM.Core;
using UnityEngine;

namespace EgoMDM.Samples.RemotePlayers
{
    /// <summary>
    /// Two local "players" replay recorded sessions to each other through an in-memory lossy channel: each player's
    /// frames are encoded (<see cref="RemotePlayerSender"/>), lost, delayed and reordered (<see cref="LossyChannel"/>)
    /// and rebuilt on the other side by an <see cref="EgoMDMBody"/> fed by a <see cref="RemotePlayerSource"/>.
    /// Leave both bodies disabled in the scene: this component wires their sources, then enables them.
    /// Sessions are replayed in a loop (the jump back to the start is a teleport for the tracker).
    /// </summary>
    [AddComponentMenu("EgoMDM/Samples/Remote Players Demo")]
    public sealed class RemotePlayersDemo : MonoBehaviour
    {
        [Serializable]
        public sealed class Player
        {
            [Tooltip("The player's recorded session (an .egosession file renamed to .bytes).")]
            public TextAsset session;
            [Tooltip("The body that shows this player on the other side (disabled in the scene).")]
            public EgoMDMBody remoteBody;
            [Tooltip("The remote player source on that body's GameObject.")]
            public RemotePlayerSource remoteSource;

            internal SessionFrames frames;
            internal RemotePlayerSender sender;
            internal LossyChannel channel;
            internal GripToWrist grip;
            internal int next;
            internal double loopStart;
            internal long bodyChanges;
        }

        [SerializeField] Player m_PlayerA = new Player();
        [SerializeField] Player m_PlayerB = new Player();

        [SerializeField, Tooltip("Messages lost, percent.")]
        [Range(0f, 50f)] float m_LossPercent = 5f;
        [SerializeField, Tooltip("Fixed one-way delay, ms.")]
        [Range(0f, 500f)] float m_LatencyMs = 30f;
        [SerializeField, Tooltip("Extra one-way delay, uniform in [0, jitter], ms: beyond a frame it reorders.")]
        [Range(0f, 300f)] float m_JitterMs = 50f;
        [SerializeField, Tooltip("Seed of the channel's losses and delays.")]
        int m_Seed = 1;

        readonly byte[] m_Buffer = new byte[PlayerMessage.MaxSize];
        readonly DeviceReading[] m_Readings = new DeviceReading[DevicePose.DeviceCount];
        bool m_Running;

        void OnEnable()
        {
            m_Running = Wire(m_PlayerA, 0) && Wire(m_PlayerB, 1);
            if (!m_Running) enabled = false;
        }

        bool Wire(Player p, int index)
        {
            if (p.session == null || p.remoteBody == null || p.remoteSource == null)
            {
                Debug.LogError($"Remote players demo: player {(char)('A' + index)} needs a session, a remote body and its remote player source.", this);
                return false;
            }
            Session session;
            try
            {
                session = SessionReader.Read(p.session.bytes).Session;
            }
            catch (SessionFormatException e)
            {
                Debug.LogError($"Remote players demo: {p.session.name} is not a session ({e.Message}).", this);
                return false;
            }
            p.frames = new SessionFrames(session);
            if (p.frames.Count < 2)
            {
                Debug.LogError($"Remote players demo: {p.session.name} has no device frames to replay.", this);
                return false;
            }
            var settings = new LossyChannelSettings { loss = m_LossPercent / 100.0, latency = m_LatencyMs / 1000.0, jitter = m_JitterMs / 1000.0 };
            p.channel = new LossyChannel(settings, (ulong)(m_Seed * 2 + index));
            p.sender = RemotePlayerSender.Create();
            p.sender.SetBody(SessionReplay.ShapeOf(session));
            // A session holds the model's controller frames, but a stream carries what a device source reads (grip
            // poses), to which the receiving body applies GripToWrist once: send the grips that give the recording.
            p.grip = GripToWrist.For(p.remoteBody.settings.controllerProfile);
            p.next = 0;
            p.loopStart = Time.realtimeSinceStartupAsDouble;
            p.bodyChanges = 0;
            p.remoteSource.ResetStream();
            p.remoteBody.deviceSource = p.remoteSource;
            p.remoteBody.enabled = true;
            return true;
        }

        void Update()
        {
            if (!m_Running) return;
            double now = Time.realtimeSinceStartupAsDouble;
            Step(m_PlayerA, now);
            Step(m_PlayerB, now);
        }

        ReadOnlySpan<DeviceReading> AsGrips(Player p, ReadOnlySpan<DeviceReading> recorded)
        {
            for (int d = 0; d < m_Readings.Length; d++)
            {
                DeviceReading r = recorded[d];
                if (d != (int)Device.Head)
                {
                    DevicePose grip = p.grip.Inverse((Device)d, new DevicePose(r.position, r.rotation, r.isTracked, r.timestamp));
                    r.position = grip.position;
                    r.rotation = grip.rotation;
                }
                m_Readings[d] = r;
            }
            return m_Readings;
        }

        void Step(Player p, double now)
        {
            // Send every frame of the session that is due, on this machine's clock (the session loops).
            for (;;)
            {
                if (p.next >= p.frames.Count)
                {
                    p.next = 0;
                    p.loopStart += p.frames.Duration;
                }
                double sendTime = p.loopStart + (p.frames.Time(p.next) - p.frames.StartTime);
                if (sendTime > now) break;
                if (p.sender.BodyDue(sendTime))
                {
                    int b = p.sender.WriteBody(sendTime, m_Buffer);
                    if (b > 0) p.channel.Send(new ReadOnlySpan<byte>(m_Buffer, 0, b), now);
                }
                int n = p.sender.WriteFrame(sendTime, AsGrips(p, p.frames.Readings(p.next)), m_Buffer);
                if (n > 0) p.channel.Send(new ReadOnlySpan<byte>(m_Buffer, 0, n), now);
                p.next++;
            }
            // Deliver what the channel lets through by now to the other side.
            int len;
            while ((len = p.channel.Receive(now, m_Buffer)) > 0) p.remoteSource.Receive(new ReadOnlySpan<byte>(m_Buffer, 0, len));
            long changes = p.remoteSource.counters.bodyChanges;
            if (changes != p.bodyChanges)
            {
                p.bodyChanges = changes;
                // EgoMDMBody takes a height: the remote avatar gets the default proportions at the sender's height.
                p.remoteBody.SetUserHeight(p.remoteSource.body.Height);
            }
        }
    }
}
