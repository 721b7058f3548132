namespace EgoMDM.Core
{
    /// <summary>Why a received message was refused (network-format.md, "Refusals"). Refused messages are counted,
    /// never thrown.</summary>
    public enum PlayerMessageError : byte
    {
        None = 0,
        /// <summary>Shorter than its kind's size (or empty).</summary>
        Truncated,
        /// <summary>Longer than its kind's size: a framing error of the transport.</summary>
        Oversized,
        /// <summary>A format version this build does not read.</summary>
        WrongVersion,
        /// <summary>A kind this version does not define.</summary>
        UnknownKind,
        /// <summary>The CRC does not match the bytes.</summary>
        BadChecksum,
        /// <summary>A checksum-valid message whose values are impossible: reserved bits set, a rotation that is not
        /// a unit quaternion's smallest three, a body that is not a valid <see cref="BodyShape"/>. The format holds no
        /// floats, so a decoded value is never NaN; this is its counterpart.</summary>
        InvalidValue,
    }
}
